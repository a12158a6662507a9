#include "sim/trajectory.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"

namespace pdw {

using nlohmann::json;

namespace {

constexpr int kFormatVersion = 1;
/// No line of a real trajectory comes near this (a frame is a few hundred bytes); it stops a
/// newline-less file such as /dev/zero from being read into memory whole.
constexpr std::size_t kMaxLineBytes = 1 << 20;
/// A quaternion this far from unit length is not a rotation (a zero one, or garbage).
constexpr double kQuaternionNormTolerance = 1e-6;

std::string FormatValue(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

template <typename Enum, int N>
Enum ParseEnum(const std::string& text, const std::string& source, int line, const char* key) {
  std::string allowed;
  for (int i = 0; i < N; ++i) {
    if (ToString(static_cast<Enum>(i)) == text) return static_cast<Enum>(i);
    allowed += (i ? ", " : "") + std::string(ToString(static_cast<Enum>(i)));
  }
  ThrowInputError(source, line, key, "unknown value '" + text + "'; allowed: " + allowed);
}

/// Reads one line of at most kMaxLineBytes; false at the end of the input.
bool ReadLine(std::istream& in, std::string& line, const std::string& source, int n) {
  line.clear();
  char c;
  while (in.get(c)) {
    if (c == '\n') return true;
    if (line.size() >= kMaxLineBytes) {
      ThrowInputError(source, n, "", "line longer than " + std::to_string(kMaxLineBytes) + " bytes: not a trajectory");
    }
    line += c;
  }
  return !line.empty();
}

/// Parses one file line and checks its values, naming the line in every message.
class LineReader {
 public:
  LineReader(const std::string& source, int line) : source_(source), line_(line) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    ThrowInputError(source_, line_, key, what);
  }
  double Number(const json& v, const std::string& key) const {
    if (!v.is_number()) Fail(key, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) Fail(key, "must be finite");
    return x;
  }
  double Range(const json& obj, const char* key, double lo, double hi) const {
    if (!obj.contains(key)) Fail(key, "missing");
    const double x = Number(obj[key], key);
    if (x < lo || x > hi) Fail(key, FormatValue(x) + " is out of range " + RangeText(lo, hi));
    return x;
  }
  Eigen::Vector3d Vec3(const json& a, const std::string& key) const {
    if (!a.is_array() || a.size() != 3) Fail(key, "expected [x, y, z]");
    return {Number(a[0], key), Number(a[1], key), Number(a[2], key)};
  }
  Eigen::Quaterniond Rotation(const json& a, std::size_t from, const std::string& key) const {
    const Eigen::Quaterniond q(Number(a[from], key), Number(a[from + 1], key), Number(a[from + 2], key),
                               Number(a[from + 3], key));
    if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) Fail(key, "the rotation quaternion must have unit length");
    return q;
  }
  const json& At(const json& obj, const char* key) const {
    if (!obj.contains(key)) Fail(key, "missing");
    return obj[key];
  }

 private:
  const std::string& source_;
  int line_;
};

GeomInfo ReadGeom(const json& g, const LineReader& r, const std::string& source, int n) {
  if (!g.is_object()) r.Fail("geoms", "each geom must be an object");
  GeomInfo info{};
  auto text = [&](const char* key) {
    const json& v = r.At(g, key);
    if (!v.is_string()) r.Fail(std::string("geoms.") + key, "must be a string");
    return v.get<std::string>();
  };
  info.shape = ParseEnum<GeomInfo::Shape, 3>(text("shape"), source, n, "geoms.shape");
  info.role = ParseEnum<GeomRole, 5>(text("role"), source, n, "geoms.role");
  info.side = ParseEnum<Side, 3>(text("side"), source, n, "geoms.side");
  info.part = ParseEnum<Part, kPartCount>(text("part"), source, n, "geoms.part");
  info.size = r.Vec3(r.At(g, "size"), "geoms.size");
  if ((info.size.array() < 0.0).any() || info.size.x() <= 0.0) r.Fail("geoms.size", "sizes must be positive (unit: m)");
  info.offset = r.Vec3(r.At(g, "offset"), "geoms.offset");
  const json& q = r.At(g, "rotation");
  if (!q.is_array() || q.size() != 4) r.Fail("geoms.rotation", "expected [w, x, y, z]");
  info.rotation = r.Rotation(q, 0, "geoms.rotation");
  return info;
}

TrajectoryFrame ReadFrame(const json& j, const LineReader& r) {
  TrajectoryFrame f;
  f.time = r.Range(j, "t", 0.0, kMaxTrajectoryTime);
  const json& pose = r.At(j, "pose");
  if (!pose.is_array() || pose.size() != static_cast<std::size_t>(kPartCount)) {
    r.Fail("pose", "expected one [x,y,z,qw,qx,qy,qz] per part (" + std::to_string(kPartCount) + ")");
  }
  for (const json& p : pose) {
    if (!p.is_array() || p.size() != 7) r.Fail("pose", "expected [x,y,z,qw,qx,qy,qz]");
    f.poses.push_back({{r.Number(p[0], "pose"), r.Number(p[1], "pose"), r.Number(p[2], "pose")}, r.Rotation(p, 3, "pose")});
  }
  const json& contacts = r.At(j, "contacts");
  if (!contacts.is_array()) r.Fail("contacts", "expected a list of [x, y, z]");
  for (const json& c : contacts) f.contacts.push_back(r.Vec3(c, "contacts"));
  const json& events = r.At(j, "events");
  if (!events.is_array()) r.Fail("events", "expected a list of strings");
  for (const json& e : events) {
    if (!e.is_string()) r.Fail("events", "expected a list of strings");
    f.events.push_back(e.get<std::string>());
  }
  const json& steps = r.At(j, "steps");
  if (!steps.is_number_integer() || steps.get<long long>() < 0 || steps.get<long long>() > 1000000) {
    r.Fail("steps", "must be an integer in [0, 1000000]");
  }
  f.steps = steps.get<int>();
  const json& en = r.At(j, "energy");
  if (!en.is_object()) r.Fail("energy", "expected {kinetic, potential, elastic}");
  f.energy = {r.Number(r.At(en, "kinetic"), "energy.kinetic"), r.Number(r.At(en, "potential"), "energy.potential"),
              r.Number(r.At(en, "elastic"), "energy.elastic")};
  return f;
}

}  // namespace

json TrajectoryHeaderJson(const Trajectory& t) {
  json geoms = json::array();
  for (const GeomInfo& g : t.geoms) {
    geoms.push_back({{"shape", ToString(g.shape)},
                     {"role", ToString(g.role)},
                     {"side", ToString(g.side)},
                     {"part", ToString(g.part)},
                     {"size", Vec(g.size)},
                     {"offset", Vec(g.offset)},
                     {"rotation", {g.rotation.w(), g.rotation.x(), g.rotation.y(), g.rotation.z()}}});
  }
  json parts = json::array();
  for (int i = 0; i < kPartCount; ++i) parts.push_back(ToString(static_cast<Part>(i)));
  return {{"format", "pdw-trajectory"}, {"version", kFormatVersion}, {"slope_deg", t.slope_deg},
          {"time_step", t.time_step},   {"record_fps", t.record_fps},  {"parts", parts},
          {"geoms", geoms}};
}

json TrajectoryFrameJson(const TrajectoryFrame& f) {
  json pose = json::array();
  for (const Pose& p : f.poses) {
    pose.push_back({p.position.x(), p.position.y(), p.position.z(), p.rotation.w(), p.rotation.x(), p.rotation.y(),
                    p.rotation.z()});
  }
  json contacts = json::array();
  for (const auto& c : f.contacts) contacts.push_back(Vec(c));
  return {{"t", f.time},
          {"pose", pose},
          {"contacts", contacts},
          {"events", f.events},
          {"steps", f.steps},
          {"energy", {{"kinetic", f.energy.kinetic}, {"potential", f.energy.potential}, {"elastic", f.energy.elastic}}}};
}

void WriteTrajectory(std::ostream& out, const Trajectory& t) {
  out << TrajectoryHeaderJson(t).dump() << "\n";
  for (const TrajectoryFrame& f : t.frames) out << TrajectoryFrameJson(f).dump() << "\n";
  if (t.result) out << json{{"result", ToJson(*t.result)}}.dump() << "\n";
  out.flush();
}

Trajectory ReadTrajectory(std::istream& in, const std::string& source) {
  Trajectory t;
  std::string line;
  int n = 0;
  auto parse = [&](const std::string& text) {
    try {
      json j = json::parse(text);
      if (!j.is_object()) ThrowInputError(source, n, "", "each line of a trajectory is a JSON object");
      return j;
    } catch (const json::parse_error& e) {
      // The byte where parsing stopped, in our words: the library's message names its own internals.
      ThrowInputError(source, n, "", "not a JSON object (malformed at byte " + std::to_string(e.byte) + ")");
    }
  };
  if (!ReadLine(in, line, source, 1)) ThrowInputError(source, 0, "", "empty trajectory file");
  n = 1;
  const json h = parse(line);
  const LineReader header(source, 1);
  if (!h.contains("format") || h["format"] != "pdw-trajectory") {
    header.Fail("format", "not a pdw trajectory (expected \"pdw-trajectory\")");
  }
  if (!h.contains("version") || h["version"] != kFormatVersion) {
    header.Fail("version", "unsupported version; this pdw reads version " + std::to_string(kFormatVersion));
  }
  t.slope_deg = header.Range(h, "slope_deg", -90.0, 90.0);
  t.time_step = header.Range(h, "time_step", 1e-6, 0.1);
  t.record_fps = header.Range(h, "record_fps", 1e-3, 1000.0);
  const json& parts = header.At(h, "parts");
  json expected_parts = json::array();
  for (int i = 0; i < kPartCount; ++i) expected_parts.push_back(ToString(static_cast<Part>(i)));
  if (parts != expected_parts) header.Fail("parts", "expected " + expected_parts.dump());
  const json& geoms = header.At(h, "geoms");
  if (!geoms.is_array() || geoms.empty()) header.Fail("geoms", "expected a non-empty list of geoms");
  for (const json& g : geoms) t.geoms.push_back(ReadGeom(g, header, source, 1));

  // NOTE: a frame more than one schedule period late, or more frames than the longest life at this
  // rate could have, is not a file pdw wrote.
  const std::size_t max_frames = static_cast<std::size_t>(kMaxTrajectoryTime * t.record_fps) + 2;
  while (ReadLine(in, line, source, n + 1)) {
    ++n;
    if (line.empty()) continue;
    const LineReader r(source, n);
    if (t.result) r.Fail("", "nothing may follow the result line");
    const json j = parse(line);
    if (j.contains("result")) {
      try {
        t.result = EvaluationFromJson(j["result"]);
      } catch (const json::exception& e) {
        r.Fail("result", std::string("malformed result: ") + e.what());
      }
      continue;
    }
    TrajectoryFrame f;
    try {
      f = ReadFrame(j, r);
    } catch (const json::exception& e) {
      r.Fail("", std::string("malformed frame: ") + e.what());
    }
    if (!t.frames.empty() && !(f.time > t.frames.back().time)) r.Fail("t", "frame times must increase");
    if (t.frames.empty() && f.time != 0.0) r.Fail("t", "the first frame is at t = 0");
    if (t.frames.size() >= max_frames) r.Fail("", "more frames than a life of " + std::to_string(kMaxTrajectoryTime) + " s has");
    t.frames.push_back(std::move(f));
  }
  if (t.frames.empty()) ThrowInputError(source, n, "", "the trajectory has no frames");
  if (!t.result) ThrowInputError(source, n, "result", "missing: the file ends without its result line (cut short?)");
  return t;
}

Trajectory ReadTrajectory(const std::string& path) {
  if (std::filesystem::is_directory(path)) ThrowInputError(path, 0, "", "is a directory, not a trajectory file");
  errno = 0;  // so that a failed open leaves its own reason there, not an older one
  std::ifstream in(path);
  if (!in) {
    const int reason = errno;
    ThrowInputError(path, 0, "", std::string("cannot open the trajectory file (") + (reason != 0 ? std::strerror(reason) : "unreadable") + ")");
  }
  return ReadTrajectory(in, path);
}

}  // namespace pdw
