#include "sim/body_model.hpp"

namespace pdw {

std::string_view ToString(Part p) {
  switch (p) {
    case Part::kTorso: return "torso";
    case Part::kUpperLeft: return "upper_left";
    case Part::kLowerLeft: return "lower_left";
    case Part::kUpperRight: return "upper_right";
    case Part::kLowerRight: return "lower_right";
    case Part::kCount: break;
  }
  return "?";
}
std::string_view ToString(GeomRole r) {
  switch (r) {
    case GeomRole::kTorso: return "torso";
    case GeomRole::kUpperLeg: return "upper_leg";
    case GeomRole::kLowerLeg: return "lower_leg";
    case GeomRole::kFoot: return "foot";
    case GeomRole::kArm: return "arm";
  }
  return "?";
}
std::string_view ToString(Side s) {
  switch (s) {
    case Side::kCentre: return "centre";
    case Side::kLeft: return "left";
    case Side::kRight: return "right";
  }
  return "?";
}
std::string_view ToString(GeomInfo::Shape s) {
  switch (s) {
    case GeomInfo::Shape::kBox: return "box";
    case GeomInfo::Shape::kCapsule: return "capsule";
    case GeomInfo::Shape::kSphere: return "sphere";
  }
  return "?";
}

}  // namespace pdw
