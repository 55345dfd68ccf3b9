#include "puma_blocks/task/motion_record.h"

namespace puma_blocks {

const char* toString(MotionKind kind) {
  switch (kind) {
    case MotionKind::TransferToPick: return "transfer-to-pick";
    case MotionKind::Descend: return "descend";
    case MotionKind::Lift: return "lift";
    case MotionKind::TransferToPlace: return "transfer-to-place";
    case MotionKind::Lower: return "lower";
    case MotionKind::Retreat: return "retreat";
    case MotionKind::Home: return "home";
  }
  return "?";
}

bool isToolLine(MotionKind kind) {
  return kind == MotionKind::Descend || kind == MotionKind::Lift || kind == MotionKind::Lower ||
         kind == MotionKind::Retreat;
}

bool endsAtGrasp(MotionKind kind) { return kind == MotionKind::Descend || kind == MotionKind::Lower; }

const char* toString(MotionMethod method) {
  switch (method) {
    case MotionMethod::ToolLine: return "tool-line";
    case MotionMethod::Direct: return "direct";
    case MotionMethod::ViaPoint: return "via-point";
    case MotionMethod::Planner: return "planner";
  }
  return "?";
}

}  // namespace puma_blocks
