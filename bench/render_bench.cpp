// Renderer throughput at 1280x720: frames per second of rendering alone (scene, multisample
// resolve, read-back, overlay) and of rendering plus H.264 encoding. Uses the reference walk
// (render/reference_scene.hpp), so the figures do not move when the simulator is retuned; and a
// frame's stages one at a time on the reference walker's own life (BM_FrameStages720p: run it
// with LP_NUM_THREADS=0).
// Run: build/bench/render_bench  (results in docs/benchmarks.md, "## Renderer")

#include <filesystem>
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>


#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <ctime>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "render/framebuffer.hpp"
#include "render/gl_context.hpp"
#include "render/decoded_video.hpp"  // tests/render: the MP4 decoded back
#include "render/playback.hpp"
#include "render/scene.hpp"
#include "render/text_overlay.hpp"
#include "render/reference_scene.hpp"
#include "render/renderer.hpp"
#include "sim/evaluate.hpp"
#include "sim/trajectory_recorder.hpp"

namespace {

using namespace pdw::render;

// CPU time of the whole process, all threads (llvmpipe's and x264's included) (unit: s). On a
// shared machine this is steadier than wall time, and on 2 idle cores wall >= CPU / 2.
double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

RenderSettings Hd(int samples = 4) {
  RenderSettings s;
  s.samples = samples;
  s.width = 1280;
  s.height = 720;
  return s;
}

void BM_RenderFrame720p(benchmark::State& state) {
  const pdw::Trajectory walk = ReferenceWalk(10.0, 60.0);
  Renderer renderer(Hd(static_cast<int>(state.range(0))));
  const CameraRig rig(walk, CameraMode::kTracking, 1280.0 / 720.0);
  const auto times = FrameTimes(walk, 30);
  std::size_t i = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    const Image& img = renderer.Frame(walk, rig, times[i++ % times.size()], Overlay{});
    benchmark::DoNotOptimize(img.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1e3 * (ProcessCpuSeconds() - cpu0) / double(state.iterations());
}
// Argument: multisample count (1 = no antialiasing, 4 = what pdw render uses).
BENCHMARK(BM_RenderFrame720p)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole 10-second reference video at 720p and 30 fps (301 frames, plus a 1 s hold), to a
// temporary file: the figure that the aim "well under 10 s" is about.
void BM_RenderAndEncodeVideo720p(benchmark::State& state) {
  const pdw::Trajectory walk = ReferenceWalk(10.0, 60.0);
  Renderer renderer(Hd());
  const std::string path = "/tmp/pdw_render_bench_" + std::to_string(::getpid()) + ".mp4";
  long long frames = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    VideoSettings vs;
    vs.fps = 30;
    frames += renderer.Video(walk, CameraMode::kTracking, path, vs, Overlay{}, 1.0);
  }
  std::remove(path.c_str());
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
  state.counters["frames"] = double(frames) / double(state.iterations());
  state.counters["cpu_ms_per_frame"] = 1e3 * (ProcessCpuSeconds() - cpu0) / double(frames);
}

// CPU time of the calling thread (unit: s).
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The reference walker's first 10 s through the one road (what `pdw render --genome` films).
pdw::Trajectory ReferenceChampion10s() {
  pdw::Config config = pdw::LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  config.simulation.max_time = 10.0;
  const pdw::Genome genome = pdw::LoadGenome(std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json", config);
  pdw::TrajectoryRecorder recorder(config.simulation.record_fps);
  pdw::Evaluate(genome, config, &recorder);
  return recorder.Take();
}

// Where one frame's time goes: the steps of Renderer::DrawScene and the encoder, one at a time on
// this thread, each ended by glFinish and timed by this thread's CPU clock. Run it with
// LP_NUM_THREADS=0 so that llvmpipe rasterises on the calling thread and every stage's work is
// counted where it happens (with rasteriser threads the calling thread only waits).
void BM_FrameStages720p(benchmark::State& state) {
  const pdw::Trajectory life = ReferenceChampion10s();
  const int w = 1280, h = 720;
  auto context = CreateOsMesaContext();
  SceneRenderer scene;
  Framebuffer plain(w, h, 1), multi(w, h, 4);
  Font font(h / 28);
  const CameraRig rig(life, CameraMode::kTracking, double(w) / h);
  const auto times = FrameTimes(life, 30);
  Image out(w, h);
  std::vector<std::uint8_t> raw(std::size_t(w) * h * 4);
  VideoSettings vs;
  const std::string path = "/tmp/pdw_render_bench_stages_" + std::to_string(::getpid()) + ".mp4";
  Mp4Encoder encoder(path, vs);
  std::array<double, 10> sum{};
  double box_area = 0;
  long long n = 0;
  const std::vector<BodyInstance> none;
  for (auto _ : state) {
    const double t = times[std::size_t(n) % times.size()];
    double c = ThreadCpuSeconds();
    auto lap = [&](int k) {
      const double now = ThreadCpuSeconds();
      sum[k] += now - c;
      c = now;
    };
    const std::vector<BodyInstance> bodies{BodyInstance{PosesAt(life, t), 0}};
    const Camera camera = rig.At(t);
    const PixelRect box = scene.BodiesBounds(life.slope_deg, life.geoms, bodies, camera, w, h);
    lap(0);
    plain.Bind();
    const PixelRect strips[] = {{0, 0, w, box.y},
                                {0, box.y + box.height, w, h - box.y - box.height},
                                {0, box.y, box.x, box.height},
                                {box.x + box.width, box.y, w - box.x - box.width, box.height}};
    for (const PixelRect& strip : strips) {
      if (strip.width > 0 && strip.height > 0) scene.Draw(life.slope_deg, life.geoms, none, camera, w, h, nullptr, &strip);
    }
    glFinish();
    lap(1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    lap(2);
    plain.ReadInto(out, w, h, 0, 0);
    lap(3);
    multi.Bind();
    scene.Draw(life.slope_deg, life.geoms, bodies, camera, w, h, &box);
    glFinish();
    lap(4);
    multi.ReadInto(out, box.width, box.height, box.x, box.y);
    lap(5);
    DrawPanel(out, font, OverlayLines(life, t, Overlay{}));
    lap(6);
    encoder.Add(out);
    lap(7);
    box_area += double(box.width) * box.height / (double(w) * h);
    ++n;
  }
  encoder.Finish();
  std::remove(path.c_str());
  const char* names[] = {"pose_camera_box", "plain_draw", "glReadPixels_full", "plain_read_flip", "ms_draw",
                         "ms_resolve_read", "overlay", "convert_encode"};
  for (int k = 0; k < 8; ++k) state.counters[std::string(names[k]) + "_ms"] = 1e3 * sum[k] / double(n);
  state.counters["convert_ms"] = 1e3 * encoder.convert_seconds() / double(n);
  state.counters["box_fraction"] = box_area / double(n);
}
BENCHMARK(BM_FrameStages720p)->Unit(benchmark::kMillisecond)->Iterations(301);

// The stages of a video one at a time, on one thread each, for "where the time goes".

// Simulation: the reference walker's first 10 s through the one road, recorded in memory (what
// `pdw render --genome` does before the first frame).
void BM_SimulateAndRecord10s(benchmark::State& state) {
  pdw::Config config = pdw::LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  config.simulation.max_time = 10.0;
  const pdw::Genome genome = pdw::LoadGenome(std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json", config);
  for (auto _ : state) {
    pdw::TrajectoryRecorder recorder(config.simulation.record_fps);
    pdw::Evaluate(genome, config, &recorder);
    benchmark::DoNotOptimize(recorder.Take().frames.size());
  }
}
BENCHMARK(BM_SimulateAndRecord10s)->Unit(benchmark::kMillisecond);

// Colour conversion and x264 alone: 331 frames (the video's count) cycled from 30 rendered ones.
// Arg: the x264 preset, 0 = superfast (pdw's default), 1 = ultrafast, 2 = veryfast. The file's
// luma PSNR against the frames' own conversion (the encoder's loss alone) and its size are
// reported beside the CPU, for the preset's quality / size / speed trade.
void BM_ConvertAndEncode720p(benchmark::State& state) {
  const char* preset = state.range(0) == 0 ? "superfast" : state.range(0) == 1 ? "ultrafast" : "veryfast";
  state.SetLabel(preset);
  const pdw::Trajectory walk = ReferenceWalk(10.0, 60.0);
  Renderer renderer(Hd());
  const CameraRig rig(walk, CameraMode::kTracking, 1280.0 / 720.0);
  std::vector<Image> frames;
  for (int i = 0; i < 30; ++i) frames.push_back(renderer.Frame(walk, rig, i / 3.0, Overlay{}));
  const std::string path = "/tmp/pdw_render_bench_enc_" + std::to_string(::getpid()) + ".mp4";
  double convert = 0;
  long long n = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    VideoSettings vs;
    vs.preset = preset;
    Mp4Encoder encoder(path, vs);
    for (int i = 0; i < 331; ++i) encoder.Add(frames[i % frames.size()]);
    encoder.Finish();
    convert += encoder.convert_seconds();
    n += encoder.frames();
  }
  state.counters["cpu_ms_per_frame"] = 1e3 * (ProcessCpuSeconds() - cpu0) / double(n);
  state.counters["convert_ms_per_frame"] = 1e3 * convert / double(n);
  std::error_code ignored;
  state.counters["file_kB"] = double(std::filesystem::file_size(path, ignored)) / 1e3;
  // PSNR of the decoded luma against the source frames' luma (RgbToYuv420's, what x264 was given).
  const auto decoded = pdw::render::testing_support::Decode(path).luma;
  const int w = frames.front().width, h = frames.front().height;
  std::vector<std::uint8_t> y(std::size_t(w) * h), u(std::size_t(w) * h / 4), v(std::size_t(w) * h / 4);
  std::uint8_t* planes[3] = {y.data(), u.data(), v.data()};
  const int strides[3] = {w, w / 2, w / 2};
  double squared = 0;
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    RgbToYuv420(frames[i % frames.size()], planes, strides);
    for (std::size_t k = 0; k < y.size(); ++k) {
      const double d = double(decoded[i][k]) - double(y[k]);
      squared += d * d;
    }
  }
  const double mse = squared / (double(decoded.size()) * double(y.size()));
  state.counters["luma_psnr_dB"] = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 999;
  state.counters["decoded_frames"] = double(decoded.size());
  std::remove(path.c_str());
}
BENCHMARK(BM_ConvertAndEncode720p)->Arg(0)->Arg(1)->Arg(2)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

BENCHMARK(BM_RenderAndEncodeVideo720p)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
