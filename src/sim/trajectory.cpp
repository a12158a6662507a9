#include "sim/trajectory.hpp"

#include <cmath>
#include <fstream>
#include <istream>
#include <numbers>
#include <ostream>

#include "core/input_error.hpp"

namespace pdw {

using nlohmann::json;

namespace {

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

std::string EventText(const SimEvent& e) {
  const char* kind = e.kind == SimEvent::Kind::kTouchdown ? "touchdown" : e.kind == SimEvent::Kind::kPass ? "pass" : "step";
  return std::string(kind) + ":" + (e.foot == Foot::kLeft ? "left" : "right");
}

template <typename Enum, int N>
Enum ParseEnum(const std::string& text, const std::string& source, int line, const char* key) {
  for (int i = 0; i < N; ++i) {
    if (ToString(static_cast<Enum>(i)) == text) return static_cast<Enum>(i);
  }
  ThrowInputError(source, line, key, "unknown value '" + text + "'");
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(std::ostream& out, double record_fps)
    : out_(out), period_(1.0 / record_fps) {}

void TrajectoryWriter::OnStart(const Simulation& sim) {
  json geoms = json::array();
  for (const GeomInfo& g : sim.geoms()) {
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
  out_ << json{{"format", "pdw-trajectory"},
               {"version", 1},
               {"slope_deg", sim.spec().slope * 180.0 / std::numbers::pi},
               {"time_step", sim.spec().time_step},
               {"record_fps", 1.0 / period_},
               {"parts", parts},
               {"geoms", geoms}}
              .dump()
       << "\n";
  WriteFrame(sim);
  next_frame_ = 1;
}

void TrajectoryWriter::OnStep(const Simulation& sim) {
  for (const SimEvent& e : sim.events()) pending_events_.push_back(EventText(e));
  if (sim.time() + 1e-12 >= next_frame_ * period_) {
    WriteFrame(sim);
    while (next_frame_ * period_ <= sim.time() + 1e-12) ++next_frame_;
  }
}

void TrajectoryWriter::OnEnd(const Simulation& sim, const Evaluation& result) {
  for (const SimEvent& e : sim.events()) pending_events_.push_back(EventText(e));
  if (sim.time() > last_written_) WriteFrame(sim);
  out_ << json{{"result", ToJson(result)}}.dump() << "\n";
  out_.flush();
}

void TrajectoryWriter::WriteFrame(const Simulation& sim) {
  json pose = json::array();
  for (int i = 0; i < kPartCount; ++i) {
    const Pose p = sim.pose(static_cast<Part>(i));
    pose.push_back({p.position.x(), p.position.y(), p.position.z(), p.rotation.w(), p.rotation.x(),
                    p.rotation.y(), p.rotation.z()});
  }
  json contacts = json::array();
  for (const auto& c : sim.contacts()) contacts.push_back(Vec(c));
  const EnergyTerms e = sim.energy();
  out_ << json{{"t", sim.time()},
               {"pose", pose},
               {"contacts", contacts},
               {"events", pending_events_},
               {"steps", sim.steps()},
               {"energy", {{"kinetic", e.kinetic}, {"potential", e.potential}, {"elastic", e.elastic}}}}
              .dump()
       << "\n";
  pending_events_.clear();
  last_written_ = sim.time();
}

Trajectory ReadTrajectory(std::istream& in, const std::string& source) {
  Trajectory t;
  std::string line;
  int n = 0;
  auto parse = [&](const std::string& text) {
    try {
      return json::parse(text);
    } catch (const json::parse_error& e) {
      ThrowInputError(source, n, "", std::string("malformed trajectory line: ") + e.what());
    }
  };
  auto vec3 = [&](const json& a, const char* key) {
    if (!a.is_array() || a.size() != 3) ThrowInputError(source, n, key, "expected [x, y, z]");
    return Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  };
  try {
    if (!std::getline(in, line)) ThrowInputError(source, 0, "", "empty trajectory file");
    ++n;
    const json h = parse(line);
    if (!h.is_object() || h.value("format", "") != "pdw-trajectory") {
      ThrowInputError(source, 1, "format", "not a pdw trajectory (expected \"pdw-trajectory\")");
    }
    if (h.value("version", 0) != 1) ThrowInputError(source, 1, "version", "unsupported version; this pdw reads version 1");
    t.slope_deg = h.at("slope_deg").get<double>();
    t.time_step = h.at("time_step").get<double>();
    t.record_fps = h.at("record_fps").get<double>();
    for (const json& g : h.at("geoms")) {
      GeomInfo info{};
      info.shape = ParseEnum<GeomInfo::Shape, 3>(g.at("shape").get<std::string>(), source, n, "shape");
      info.role = ParseEnum<GeomRole, 5>(g.at("role").get<std::string>(), source, n, "role");
      info.side = ParseEnum<Side, 3>(g.at("side").get<std::string>(), source, n, "side");
      info.part = ParseEnum<Part, kPartCount>(g.at("part").get<std::string>(), source, n, "part");
      info.size = vec3(g.at("size"), "size");
      info.offset = vec3(g.at("offset"), "offset");
      const json& q = g.at("rotation");
      info.rotation = Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(),
                                         q.at(3).get<double>());
      t.geoms.push_back(info);
    }
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      const json j = parse(line);
      if (j.contains("result")) {
        t.result = j["result"];
        continue;
      }
      TrajectoryFrame f;
      f.time = j.at("t").get<double>();
      const json& pose = j.at("pose");
      if (!pose.is_array() || pose.size() != static_cast<std::size_t>(kPartCount)) {
        ThrowInputError(source, n, "pose", "expected one [x,y,z,qw,qx,qy,qz] per part (" + std::to_string(kPartCount) + ")");
      }
      for (const json& p : pose) {
        if (!p.is_array() || p.size() != 7) ThrowInputError(source, n, "pose", "expected [x,y,z,qw,qx,qy,qz]");
        Pose q{{p[0].get<double>(), p[1].get<double>(), p[2].get<double>()},
               Eigen::Quaterniond(p[3].get<double>(), p[4].get<double>(), p[5].get<double>(), p[6].get<double>())};
        if (!q.position.allFinite() || !std::isfinite(q.rotation.norm())) {
          ThrowInputError(source, n, "pose", "non-finite value");
        }
        f.poses.push_back(q);
      }
      for (const json& c : j.at("contacts")) f.contacts.push_back(vec3(c, "contacts"));
      for (const json& e : j.at("events")) f.events.push_back(e.get<std::string>());
      f.steps = j.at("steps").get<int>();
      const json& en = j.at("energy");
      f.energy = {en.at("kinetic").get<double>(), en.at("potential").get<double>(), en.at("elastic").get<double>()};
      t.frames.push_back(std::move(f));
    }
  } catch (const json::exception& e) {
    ThrowInputError(source, n, "", std::string("malformed trajectory: ") + e.what());
  }
  if (t.frames.empty()) ThrowInputError(source, n, "", "the trajectory has no frames");
  return t;
}

Trajectory ReadTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowInputError(path, 0, "", "cannot open the trajectory file");
  return ReadTrajectory(in, path);
}

}  // namespace pdw
