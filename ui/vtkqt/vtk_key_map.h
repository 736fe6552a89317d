#pragma once
// Qt key events → what VTK's interactor expects: an ASCII code and an X11-style keysym.
#include <QKeyEvent>

namespace fc::ui {

struct VtkKey {
  char ascii = 0;              // 0 when the key has no ASCII code
  const char* keysym = nullptr;  // static string, e.g. "Left", "Return", "r"
};

VtkKey toVtkKey(const QKeyEvent& e);

}  // namespace fc::ui
