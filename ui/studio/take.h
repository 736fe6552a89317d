#pragma once
// The studio's recorded takes: core's Take (core/export/take.h: per frame the time, tracking
// status, head pose, the avatar's transform, the rig's centre displacements and δv), made from
// the live pipeline's frames and saved / loaded with Qt's files (atomic save: QSaveFile). The
// format and its checks are core's, so the studio, `facecloner export` and the fuzzer read a
// take the same way (docs/cloning.md "Takes"); a take plays back identically because playback
// re-applies exactly these numbers.
#include "core/clone/clone_pipeline.h"
#include "core/export/take.h"

#include <QString>

namespace fc::ui {

using fc::Take;
using fc::TakeFrame;

TakeFrame takeFrameFrom(const ClonedFrame& f);
// Throws std::runtime_error naming the file and the problem (field, frame).
void writeTake(const Take& take, const QString& path);
// A take, or an anim.json of `facecloner clone` written with displacements.
Take readTake(const QString& path);

}  // namespace fc::ui
