#include "ui/vtkqt/vtk_key_map.h"

#include <array>

namespace fc::ui {

VtkKey toVtkKey(const QKeyEvent& e) {
  switch (e.key()) {
    case Qt::Key_Left: return {0, "Left"};
    case Qt::Key_Right: return {0, "Right"};
    case Qt::Key_Up: return {0, "Up"};
    case Qt::Key_Down: return {0, "Down"};
    case Qt::Key_Return: return {'\r', "Return"};
    case Qt::Key_Enter: return {'\r', "KP_Enter"};
    case Qt::Key_Escape: return {27, "Escape"};
    case Qt::Key_Space: return {' ', "space"};
    case Qt::Key_Delete: return {127, "Delete"};
    case Qt::Key_Backspace: return {8, "BackSpace"};
    case Qt::Key_Tab: return {'\t', "Tab"};
    case Qt::Key_Shift: return {0, "Shift_L"};
    case Qt::Key_Control: return {0, "Control_L"};
    case Qt::Key_Alt: return {0, "Alt_L"};
    default: break;
  }
  // Printable ASCII: VTK's keysym for a letter or digit is the character itself.
  static std::array<char[2], 128> names = [] {
    std::array<char[2], 128> n{};
    for (int i = 0; i < 128; ++i) { n[i][0] = char(i); n[i][1] = 0; }
    return n;
  }();
  const QString text = e.text();
  if (text.size() == 1 && text[0].unicode() >= 32 && text[0].unicode() < 127) {
    const char c = char(text[0].unicode());
    return {c, names[size_t(c)]};
  }
  return {};
}

}  // namespace fc::ui
