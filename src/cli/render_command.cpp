// pdw render: pictures and videos of one body's life, from a trajectory file, a genome and config,
// or a run directory (its champion or the best of a generation, replayed from the run's own config).


#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/body_source.hpp"
#include "cli/commands.hpp"
#include "cli/numeric_option.hpp"
#include "cli/path_checks.hpp"
#include "cli/remove_on_signal.hpp"
#include "core/config.hpp"
#include "core/genes.hpp"
#include "core/genome.hpp"
#include "core/input_error.hpp"
#include "evo/run_format.hpp"
#include "render/partial_output.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "sim/evaluate.hpp"
#include "sim/trajectory_recorder.hpp"

namespace pdw::cli {

namespace {

namespace fs = std::filesystem;

/// Panels in one side-by-side picture or video: a 3 x 3 grid at most, still readable at 720p.
constexpr std::size_t kMaxPanels = 9;

struct RenderOptions {
  // Each source option may be given several times: several sources make a side-by-side picture.
  std::vector<std::string> trajectories, genomes, configs, runs, titles;
  std::string out, camera = "tracking";
  std::string x264_preset = render::VideoSettings{}.preset;
  bool champion = false, filmstrip = false, contact_sheet = false;
  int generation = -1, width = 1280, height = 720, fps = 30, crf = 20, poses = 8;
  double time = std::numeric_limits<double>::quiet_NaN();
  double hold = 1.0;
};

/// Simulates `genome` and records its life in memory: what evolution scored, drawn without a file.
Trajectory SimulateToTrajectory(const Genome& genome, const Config& config) {
  TrajectoryRecorder recorder(config.simulation.record_fps);
  Evaluate(genome, config, &recorder);
  return recorder.Take();
}

/// One life to draw, and where it came from (before it is simulated).
struct Source {
  std::string trajectory, genome, config, run;
  std::string title;
};

/// The sources in order: trajectories, then genome and config pairs, then runs. A genome with
/// several configs is one body on several slopes; several genomes with one config share it.
std::vector<Source> Sources(const RenderOptions& o) {
  std::vector<Source> sources;
  for (const std::string& t : o.trajectories) {
    Source s;
    s.trajectory = t;
    sources.push_back(s);
  }
  const std::size_t ng = o.genomes.size(), nc = o.configs.size();
  if (ng == 0 && nc > 0) ThrowInputError("", 0, "--config", "--genome and --config go together");
  if (nc == 0 && ng > 0) ThrowInputError("", 0, "--genome", "--genome and --config go together");
  if (ng > 1 && nc > 1 && ng != nc) {
    ThrowInputError("", 0, "--genome/--config",
                    std::to_string(ng) + " genomes and " + std::to_string(nc) +
                        " configs: give one config for every genome, one genome for every config, or as many of each");
  }
  for (std::size_t i = 0; i < std::max(ng, nc); ++i) {
    Source s;
    s.genome = o.genomes[ng == 1 ? 0 : i];
    s.config = o.configs[nc == 1 ? 0 : i];
    s.title = fs::path(s.genome).stem().string();
    // One body on several configs (slopes): the panels are told apart by their configs.
    if (nc > 1) s.title += " on " + fs::path(s.config).stem().string();
    sources.push_back(s);
  }
  for (const std::string& r : o.runs) {
    Source s;
    s.run = r;
    sources.push_back(s);
  }
  return sources;
}

void Validate(const RenderOptions& o, const std::vector<Source>& sources, bool video) {
  if (sources.empty()) ThrowInputError("", 0, "render", "give a source: --trajectory, --genome with --config, or --run");
  if ((o.champion || o.generation >= 0) && o.runs.empty()) ThrowInputError("", 0, o.champion ? "--champion" : "--generation", "needs --run");
  if (o.champion && o.generation >= 0) ThrowInputError("", 0, "--generation", "give --champion or --generation, not both");
  if (video && (o.width % 2 || o.height % 2)) {
    ThrowInputError("", 0, "--width/--height", "an mp4 needs even dimensions (yuv420p), got " + std::to_string(o.width) + "x" + std::to_string(o.height));
  }
  if (!render::IsX264Preset(o.x264_preset)) {
    ThrowInputError("", 0, "--x264-preset", "unknown preset '" + o.x264_preset + "' (expected " + render::kX264Presets + ")");
  }
  if (video && (o.filmstrip || o.contact_sheet)) ThrowInputError("", 0, o.filmstrip ? "--filmstrip" : "--contact-sheet", "makes a picture: use --out FILE.png");
  if (o.filmstrip && o.contact_sheet) ThrowInputError("", 0, "--filmstrip", "give --filmstrip or --contact-sheet, not both");
  if (sources.size() > 1 && (o.filmstrip || o.contact_sheet)) {
    ThrowInputError("", 0, o.filmstrip ? "--filmstrip" : "--contact-sheet",
                    "draws one life: give one source (got " + std::to_string(sources.size()) + ")");
  }
  if (sources.size() > kMaxPanels) {
    ThrowInputError("", 0, "render", std::to_string(sources.size()) + " sources: at most " + std::to_string(kMaxPanels) + " panels");
  }
  if (!o.titles.empty() && o.titles.size() != sources.size()) {
    ThrowInputError("", 0, "--title", "give one --title per source (" + std::to_string(sources.size()) + "), got " +
                                          std::to_string(o.titles.size()));
  }
  // Every file this render reads, so that --out can never be one of them.
  std::vector<std::string> inputs;
  for (const Source& s : sources) {
    if (!s.trajectory.empty()) {
      CheckInputFile(s.trajectory, "--trajectory", "trajectory file");
      inputs.push_back(s.trajectory);
    } else if (!s.genome.empty()) {
      CheckInputFile(s.genome, "--genome");
      CheckInputFile(s.config, "--config");
      inputs.push_back(s.genome);
      inputs.push_back(s.config);
    } else {
      CheckInputDirectory(s.run, "--run", "run directory");
      for (const char* file : {"config.yaml", "individuals.csv", "generations.csv", "champion.json"}) {
        inputs.push_back((fs::path(s.run) / file).string());
      }
    }
  }
  CheckOutputFile(o.out, "--out", inputs);
}

/// Reads or simulates one source into a trajectory, and names its panel.
Trajectory LoadSource(const Source& s, const RenderOptions& o, render::Overlay& overlay) {
  Trajectory trajectory;
  if (!s.trajectory.empty()) {
    trajectory = ReadTrajectory(s.trajectory);
    overlay.title = fs::path(s.trajectory).stem().string();
  } else if (!s.genome.empty()) {
    const Config config = LoadConfig(s.config);
    trajectory = SimulateToTrajectory(LoadGenome(s.genome, config), config);
    overlay.title = s.title;
  } else {
    const fs::path dir(s.run);
    if (!fs::is_directory(dir)) ThrowInputError(s.run, 0, "--run", "not a run directory (it does not exist)");
    const std::string config_path = (dir / kConfigFile).string();
    if (!fs::exists(config_path)) ThrowInputError(config_path, 0, "--run", "missing: a run directory holds config.yaml");
    // Replay from the run's own config, so the body lives the life it was scored on.
    const Config config = LoadConfig(config_path);
    if (o.generation >= 0) {
      trajectory = SimulateToTrajectory(BestOfGeneration((dir / kIndividualsFile).string(), o.generation, config), config);
      overlay.generation = std::to_string(o.generation);
    } else {
      const std::string champion = (dir / kChampionFile).string();
      if (!fs::exists(champion)) ThrowInputError(champion, 0, "--champion", "missing: the run has no champion yet");
      const ChampionRecord c = ReadChampion(champion);
      trajectory = SimulateToTrajectory(GenomeFromJson(ChampionGenesJson(c), config, champion), config);
      overlay.generation = std::to_string(c.generation) + " (champion)";
    }
    overlay.title = fs::absolute(dir).lexically_normal().filename().string();
    if (overlay.title.empty()) overlay.title = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  }
  return trajectory;
}

int Run(const RenderOptions& o) {
  const std::string ext = fs::path(o.out).extension().string();
  if (ext != ".mp4" && ext != ".png") ThrowInputError(o.out, 0, "--out", "must end in .mp4 (video) or .png (picture)");
  const bool video = ext == ".mp4";
  const std::vector<Source> sources = Sources(o);
  Validate(o, sources, video);
  // A SIGINT or SIGTERM before the picture or video is complete removes its temporary and ends the
  // process as the signal would: a stopped render leaves neither OUT nor a partial file.
  const RemoveOnSignal guard(render::PartialOutputPath(o.out), "--out");
  const render::CameraMode camera = render::ParseCameraMode(o.camera);

  std::vector<Trajectory> lives;
  std::vector<render::Overlay> overlays(sources.size());
  for (std::size_t i = 0; i < sources.size(); ++i) {
    lives.push_back(LoadSource(sources[i], o, overlays[i]));
    if (!o.titles.empty()) overlays[i].title = o.titles[i];
  }
  double t_end = 0;
  for (const Trajectory& t : lives) t_end = std::max(t_end, t.frames.back().time);
  if (!std::isnan(o.time) && (o.time < lives.front().frames.front().time || o.time > t_end)) {
    ThrowInputError("", 0, "--time", "outside the life, which spans [" + std::to_string(lives.front().frames.front().time) +
                                         ", " + std::to_string(t_end) + "] s");
  }

  render::RenderSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  render::Renderer renderer(settings, &std::cerr);
  if (video) {
    render::VideoSettings vs;
    vs.fps = o.fps;
    vs.crf = o.crf;
    vs.preset = o.x264_preset;
    std::vector<render::Renderer::VideoSource> video_sources;
    for (std::size_t i = 0; i < lives.size(); ++i) video_sources.push_back({&lives[i], overlays[i]});
    const long long frames = renderer.Video(video_sources, camera, o.out, vs, o.hold);
    std::cerr << "pdw render: " << o.out << ": " << frames << " frames at " << o.fps << " fps"
              << (lives.size() > 1 ? ", " + std::to_string(lives.size()) + " panels" : std::string()) << "\n";
    return 0;
  }
  render::Image picture;
  if (o.filmstrip) {
    picture = renderer.Filmstrip(lives.front(), o.poses, overlays.front());
  } else if (o.contact_sheet) {
    picture = renderer.ContactSheet(lives.front(), camera, 4, overlays.front());
  } else {
    const double t = std::isnan(o.time) ? t_end : o.time;
    const render::PanelGrid grid = render::LayoutPanels(int(lives.size()), o.width, o.height);
    const double aspect = lives.size() == 1 ? double(o.width) / o.height : double(grid.width) / grid.height;
    std::vector<render::CameraRig> rigs;
    for (const Trajectory& life : lives) rigs.emplace_back(life, camera, aspect);
    std::vector<render::PanelView> panels;
    for (std::size_t i = 0; i < lives.size(); ++i) panels.push_back({&lives[i], &rigs[i], overlays[i]});
    picture = renderer.Frame(panels, t);
  }
  render::WritePng(o.out, picture);
  std::cerr << "pdw render: " << o.out << ": " << picture.width << "x" << picture.height << "\n";
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Action& action) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a body's life to a video (.mp4) or a picture (.png), headless");
  // NOTE: every source option may be repeated; several sources make a side-by-side picture or
  // video, one panel each, on one clock.
  cmd->add_option("--trajectory", opt->trajectories, "A trajectory file written by pdw simulate --trajectory (repeatable)")
      ->take_all();
  cmd->add_option("--genome", opt->genomes, "A genome file to simulate (with --config; repeatable)")->take_all();
  cmd->add_option("--config", opt->configs, "The config to simulate --genome with (repeatable: one body on several slopes)")
      ->take_all();
  cmd->add_option("--run", opt->runs, "A run directory: replays its champion (default) or --generation G (repeatable)")
      ->take_all();
  cmd->add_flag("--champion", opt->champion, "With --run: the run's champion (champion.json)");
  // NOTE: -1 (the default) means "not given"; the range keeps a user from giving it.
  AddNumericOption(cmd, "--generation", opt->generation, "With --run: the fittest individual of generation G", 0,
                   999999);
  cmd->add_option("--out", opt->out, "Output file: .mp4 for a video, .png for a picture")->required();
  AddNumericOption(cmd, "--width", opt->width, "Width in pixels (even for .mp4)", 16, 7680, "px")->capture_default_str();
  AddNumericOption(cmd, "--height", opt->height, "Height in pixels (even for .mp4)", 16, 4320, "px")->capture_default_str();
  AddNumericOption(cmd, "--fps", opt->fps, "Video frames per simulated second", 1, 240)->capture_default_str();
  AddNumericOption(cmd, "--crf", opt->crf, "H.264 quality: 0 lossless .. 51 worst", 0, 51)->capture_default_str();
  cmd->add_option("--x264-preset", opt->x264_preset,
                  "H.264 speed preset: ultrafast (quickest, larger files) .. veryslow (smallest files)")
      ->capture_default_str();
  cmd->add_option("--camera", opt->camera, "tracking, side, front or three-quarter")->capture_default_str();
  // --time's upper bound is simulation.max_time's; the life it falls in is checked once it is known.
  AddNumericOption(cmd, "--time", opt->time, "With a .png: the simulated time to show (default: the end)", 0.0, 3600.0,
                   "s");
  AddNumericOption(cmd, "--hold", opt->hold, "Seconds of video that hold the last frame", 0.0, 60.0, "s")
      ->capture_default_str();
  cmd->add_flag("--filmstrip", opt->filmstrip, "With a .png: several poses of the gait on one picture");
  AddNumericOption(cmd, "--poses", opt->poses, "Poses on a filmstrip", 2, 64)->capture_default_str();
  cmd->add_flag("--contact-sheet", opt->contact_sheet, "With a .png: a 4x4 sheet of frames");
  cmd->add_option("--title", opt->titles, "Overlay title (default: the run, genome or trajectory name); one per source")
      ->take_all();
  cmd->callback([opt, &action] { action = [opt] { return Run(*opt); }; });
}

}  // namespace pdw::cli
