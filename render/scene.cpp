#include "render/scene.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pdw::render {

namespace {

constexpr double kPi = std::numbers::pi;
enum List : unsigned { kSphere, kHemisphere, kCylinder, kCube, kIncline, kListCount };

// The incline patch: kPatchX tiles either side of the origin in x and kPatchY in y; it is moved in
// steps of two tiles to follow the camera, so the checker pattern stays fixed on the slope.
constexpr int kPatchX = 80, kPatchY = 40;

// Light: fixed in the display frame, from above, slightly uphill and from the viewer's side.
const Eigen::Vector3d kLightFrom = Eigen::Vector3d(-0.35, -0.55, 1.0).normalized();

constexpr int kSphereStacks = 10, kSphereSlices = 18;

// A vertex of the unit sphere's mesh: latitude `stack` of kSphereStacks from the south pole, longitude
// `slice` of kSphereSlices.
Eigen::Vector3d SphereVertex(int stack, int slice) {
  const double a = kPi * stack / kSphereStacks - kPi / 2, b = 2 * kPi * slice / kSphereSlices;
  return {std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a)};
}

// Radius 1; the upper half (z >= 0) only when `half`, for capsule caps (half the triangles).
void UnitSphere(bool half) {
  for (int i = half ? kSphereStacks / 2 : 0; i < kSphereStacks; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= kSphereSlices; ++j) {
      for (int k : {i + 1, i}) {
        const Eigen::Vector3d v = SphereVertex(k, j);
        glNormal3d(v.x(), v.y(), v.z());
        glVertex3d(v.x(), v.y(), v.z());
      }
    }
    glEnd();
  }
}

// The unit sphere's vertices, and those of its upper half (from the equator up): the corners of
// every triangle drawn, so their projections bound the pixels a sphere or a capsule cap covers.
const std::vector<Eigen::Vector3d>& SphereVertices(bool half) {
  static const auto vertices = [](int first) {
    std::vector<Eigen::Vector3d> v;
    for (int i = first; i <= kSphereStacks; ++i) {
      for (int j = 0; j < kSphereSlices; ++j) v.push_back(SphereVertex(i, j));
    }
    return v;
  };
  static const std::vector<Eigen::Vector3d> whole = vertices(0), upper = vertices(kSphereStacks / 2);
  return half ? upper : whole;
}

// Radius 1, axis z, from z = -0.5 to 0.5 (a capsule's axis is its local z).
void UnitCylinder() {
  constexpr int slices = 18;
  glBegin(GL_QUAD_STRIP);
  for (int j = 0; j <= slices; ++j) {
    const double b = 2 * kPi * j / slices;
    glNormal3d(std::cos(b), std::sin(b), 0);
    glVertex3d(std::cos(b), std::sin(b), 0.5);
    glVertex3d(std::cos(b), std::sin(b), -0.5);
  }
  glEnd();
}

void UnitCube() {
  static const int faces[6][4][3] = {
      {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},     {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},     {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},     {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}}};
  static const int normals[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3i(normals[f][0], normals[f][1], normals[f][2]);
    for (const auto& v : faces[f]) glVertex3d(0.5 * v[0], 0.5 * v[1], 0.5 * v[2]);
  }
  glEnd();
}

// One large quad with a repeating checker texture: two triangles rasterise far faster on llvmpipe
// than thousands of tiles, and the mipmaps keep the distant checker from shimmering.
constexpr int kCheckerTexels = 64;  // per texture edge; the texture holds 2 x 2 tiles

void Incline(const SceneStyle& s) {
  // NOTE: in cells of kCellTiles tiles, not one quad: llvmpipe interpolates texture coordinates
  // badly on huge triangles clipped by the near plane (the checker vanished in the front view).
  constexpr int kCellTiles = 8;
  glColor3f(1, 1, 1);
  glNormal3d(0, 0, 1);
  glBegin(GL_QUADS);
  for (int i = -kPatchX; i < kPatchX; i += kCellTiles) {
    for (int j = -kPatchY; j < kPatchY; j += kCellTiles) {
      for (const auto& [di, dj] : {std::pair{0, 0}, {kCellTiles, 0}, {kCellTiles, kCellTiles}, {0, kCellTiles}}) {
        // Texture coordinate = tiles / 2: the texture holds 2 x 2 tiles.
        glTexCoord2d((i + di) / 2.0, (j + dj) / 2.0);
        glVertex3d((i + di) * s.tile, (j + dj) * s.tile, 0);
      }
    }
  }
  glEnd();
}

unsigned CheckerTexture(const SceneStyle& s) {
  std::vector<unsigned char> texels(kCheckerTexels * kCheckerTexels * 3);
  for (int y = 0; y < kCheckerTexels; ++y) {
    for (int x = 0; x < kCheckerTexels; ++x) {
      const bool light = (x < kCheckerTexels / 2) == (y < kCheckerTexels / 2);
      const Rgb& c = light ? s.tile_light : s.tile_dark;
      for (int k = 0; k < 3; ++k) texels[(y * kCheckerTexels + x) * 3 + k] = static_cast<unsigned char>(c[k] * 255 + 0.5f);
    }
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, kCheckerTexels, kCheckerTexels, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  // NOTE: bilinear within the nearest mip level, not trilinear: half the texel fetches on llvmpipe,
  // and the level seams do not show on a checker seen at a walker's distance.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

// The checker computed per pixel, in place of the mipmapped texture above: on llvmpipe the texture's
// coordinates and lookups were the plain pass's costliest part (docs/benchmarks.md, "session 5").
// A bilinear lookup in mip level k of a checker whose tiles are whole texels is the checker averaged
// over a box 2^k texels wide (the same in s and t: bilinear interpolation is separable, and the
// checker is 0.5 + 0.5 sx sy); the shader averages over a box as wide as the pixel's footprint (the
// largest texture-space derivative, at least one texel, as the texture's level is chosen), so it
// gives the texture's picture but for a few levels where the texture switched level.
// NOTE: the box is not rounded to a power of two (the level): log2 and exp2 per pixel cost more
// than the texture did. Lighting and the fog coordinate come from the fixed-function vertex stage;
// the fog is applied here, as the fixed-function fragment stage did (linear in the eye-plane distance).
constexpr const char* kCheckerShader = R"(
uniform vec3 light_tile, dark_tile;  // texel colours, 8-bit values / 255
// The square wave +1 / -1 of period 1 (+1 on [0, 0.5)) averaged over [u - w/2, u + w/2]: the
// difference of its integral, 0.5 - |fract(x) - 0.5|, at the two ends, over w.
float Box(float u, float w, float inv_w) {
  return (abs(fract(u - 0.5 * w) - 0.5) - abs(fract(u + 0.5 * w) - 0.5)) * inv_w;
}
void main() {
  vec2 st = gl_TexCoord[0].st;
  vec2 dx = abs(dFdx(st)), dy = abs(dFdy(st));
  float w = max(max(max(dx.x, dx.y), max(dy.x, dy.y)), 1.0 / TEXELS);
  float inv_w = 1.0 / w;
  float c = 0.5 + 0.5 * Box(st.s, w, inv_w) * Box(st.t, w, inv_w);
  vec3 lit = gl_Color.rgb * mix(dark_tile, light_tile, c);
#ifdef FOG
  lit = mix(gl_Fog.color.rgb, lit, clamp((gl_Fog.end - gl_FogFragCoord) * gl_Fog.scale, 0.0, 1.0));
#endif
  gl_FragColor = vec4(lit, gl_Color.a);
}
)";

unsigned CheckerProgram(const SceneStyle& s) {
  const GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
  // The header: the version, the texture's size and whether to fog.
  const std::string src = "#version 110\n#define TEXELS " + std::to_string(kCheckerTexels) + ".0\n" +
                          (s.fog ? "#define FOG\n" : "") + kCheckerShader;
  const char* text = src.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  std::string log(2048, '\0');
  if (!ok) {
    glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error("OpenGL: the checker shader does not compile: " + std::string(log.c_str()));
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glDeleteShader(shader);  // kept alive by the program
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error("OpenGL: the checker shader does not link: " + std::string(log.c_str()));
  }
  // The texture's 8-bit texels, so the two checkers give the same colours.
  auto texel = [](const Rgb& c, int k) { return float(static_cast<unsigned char>(c[k] * 255 + 0.5f)) / 255.0f; };
  glUseProgram(program);
  glUniform3f(glGetUniformLocation(program, "light_tile"), texel(s.tile_light, 0), texel(s.tile_light, 1),
              texel(s.tile_light, 2));
  glUniform3f(glGetUniformLocation(program, "dark_tile"), texel(s.tile_dark, 0), texel(s.tile_dark, 1),
              texel(s.tile_dark, 2));
  glUseProgram(0);
  return program;
}

void MultMatrix(const Eigen::Matrix4d& m) { glMultMatrixd(m.data()); }

Eigen::Matrix4d Transform(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = t;
  return m;
}

// Clip-space transform that maps the pixels of `window` (of a width x height picture) onto the
// whole viewport, so a sub-rectangle can be drawn on its own with the same pixel grid.
Eigen::Matrix4d WindowMatrix(const PixelRect* window, int width, int height) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (!window) return m;
  // Window edges in normalised device coordinates (GL y points up; picture rows point down).
  const double x0 = 2.0 * window->x / width - 1, x1 = 2.0 * (window->x + window->width) / width - 1;
  const double y1 = 1 - 2.0 * window->y / height, y0 = 1 - 2.0 * (window->y + window->height) / height;
  m(0, 0) = 2 / (x1 - x0);
  m(0, 3) = -(x1 + x0) / (x1 - x0);
  m(1, 1) = 2 / (y1 - y0);
  m(1, 3) = -(y1 + y0) / (y1 - y0);
  return m;
}

// Flattens the slope frame onto the incline along the key light, lifted 2 mm against z-fighting.
Eigen::Matrix4d ShadowMatrix(const Eigen::Matrix3d& to_display) {
  const Eigen::Vector3d d = -(to_display.transpose() * kLightFrom);
  Eigen::Matrix4d flatten = Eigen::Matrix4d::Identity();
  flatten(0, 2) = -d.x() / d.z();
  flatten(1, 2) = -d.y() / d.z();
  flatten(2, 2) = 0;
  flatten(2, 3) = 0.002;
  return flatten;
}

Rgb Faded(const Rgb& c, float fade) {
  return {c[0] + (1 - c[0]) * fade, c[1] + (1 - c[1]) * fade, c[2] + (1 - c[2]) * fade};
}

}  // namespace

SceneRenderer::SceneRenderer(SceneStyle style) : style_(style) {
  lists_ = glGenLists(kListCount);
  glNewList(lists_ + kSphere, GL_COMPILE);
  UnitSphere(false);
  glEndList();
  glNewList(lists_ + kHemisphere, GL_COMPILE);
  UnitSphere(true);
  glEndList();
  glNewList(lists_ + kCylinder, GL_COMPILE);
  UnitCylinder();
  glEndList();
  glNewList(lists_ + kCube, GL_COMPILE);
  UnitCube();
  glEndList();
  if (style_.checker == CheckerKind::kShader) {
    checker_program_ = CheckerProgram(style_);
  } else {
    checker_ = CheckerTexture(style_);
  }
  glNewList(lists_ + kIncline, GL_COMPILE);
  Incline(style_);
  glEndList();
}

SceneRenderer::~SceneRenderer() {
  glDeleteLists(lists_, kListCount);
  if (checker_) glDeleteTextures(1, &checker_);
  if (checker_program_) glDeleteProgram(checker_program_);
}

namespace {

// The rows [first, last) of a `width` x `height` picture (top row 0) where the incline, the quad of
// `corners` (slope frame, in order around it) seen through `clip_from_slope`, may leave a pixel
// uncovered; first == last when it covers every pixel. Conservative by a pixel either way, so that
// drawing the sky only in these rows changes no pixel.
std::pair<int, int> UncoveredRows(const Eigen::Matrix4d& clip_from_slope, const std::array<Eigen::Vector3d, 4>& corners,
                                  int width, int height) {
  // The quad in clip space, cut by the near plane (z >= -w).
  std::vector<Eigen::Vector4d> in, poly;
  for (const Eigen::Vector3d& c : corners) in.push_back(clip_from_slope * c.homogeneous());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector4d& a = in[i];
    const Eigen::Vector4d& b = in[(i + 1) % in.size()];
    const double da = a.z() + a.w(), db = b.z() + b.w();
    if (da >= 0) poly.push_back(a);
    if ((da >= 0) != (db >= 0)) poly.push_back(a + (b - a) * (da / (da - db)));
  }
  std::vector<Eigen::Vector2d> px;  // pixels, y down
  for (const Eigen::Vector4d& v : poly) {
    if (v.w() <= 0) return {0, height};
    px.emplace_back((v.x() / v.w() + 1) / 2 * width, (1 - v.y() / v.w()) / 2 * height);
  }
  // Whether the horizontal line at y lies inside the polygon across the whole picture (+- 1 px).
  auto spans = [&](double y) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < px.size(); ++i) {
      const Eigen::Vector2d& a = px[i];
      const Eigen::Vector2d& b = px[(i + 1) % px.size()];
      if ((a.y() <= y) == (b.y() <= y)) continue;
      const double x = a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return lo <= -1 && hi >= width + 1;
  };
  int first = height, last = 0;
  for (int r = 0; r < height; ++r) {
    // NOTE: a convex polygon that holds both lines holds the band between them: row r and a pixel
    // more either way.
    if (px.size() >= 3 && spans(r - 1.0) && spans(r + 2.0)) continue;
    first = std::min(first, r);
    last = r + 1;
  }
  return first < last ? std::pair{first, last} : std::pair{0, 0};
}

// The sky: a vertical gradient at the far plane, drawn after the incline so that the depth test
// skips the pixels the incline already covers (a full-screen quad is not free on llvmpipe).
void DrawSky(const SceneStyle& style, const Eigen::Matrix4d& window) {
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_TEXTURE_2D);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadMatrixd(window.data());
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(style.sky_horizon[0], style.sky_horizon[1], style.sky_horizon[2]);
  glVertex3d(-1, -1, 1);
  glVertex3d(1, -1, 1);
  glColor3f(style.sky_top[0], style.sky_top[1], style.sky_top[2]);
  glVertex3d(1, 1, 1);
  glVertex3d(-1, 1, 1);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopAttrib();
}

}  // namespace

void SceneRenderer::DrawBodies(const std::vector<GeomInfo>& geoms, const std::vector<BodyInstance>& bodies,
                               bool shadow) const {
  for (const BodyInstance& body : bodies) {
    for (const GeomInfo& g : geoms) {
      const auto part = static_cast<std::size_t>(g.part);
      if (part >= body.poses.size()) continue;
      const Pose& pose = body.poses[part];
      if (!shadow) {
        const Rgb& base = g.side == Side::kLeft ? style_.left : g.side == Side::kRight ? style_.right : style_.centre;
        // Feet and arms a shade darker than the legs of their side, so the parts read apart.
        const float k = (g.role == GeomRole::kFoot || g.role == GeomRole::kArm) ? 0.75f : 1.0f;
        const Rgb c = Faded({base[0] * k, base[1] * k, base[2] * k}, body.fade);
        glColor3f(c[0], c[1], c[2]);
      }
      glPushMatrix();
      MultMatrix(Transform(pose.position, pose.rotation) * Transform(g.offset, g.rotation));
      switch (g.shape) {
        case GeomInfo::Shape::kBox:
          glScaled(g.size.x(), g.size.y(), g.size.z());
          glCallList(lists_ + kCube);
          break;
        case GeomInfo::Shape::kSphere:
          glScaled(g.size.x(), g.size.x(), g.size.x());
          glCallList(lists_ + kSphere);
          break;
        case GeomInfo::Shape::kCapsule: {
          const double r = g.size.x(), len = g.size.y();
          for (double end : {-0.5, 0.5}) {
            // A hemisphere facing out of each end; the negative scale mirrors it for the lower cap.
            glPushMatrix();
            glTranslated(0, 0, end * len);
            glScaled(r, r, end > 0 ? r : -r);
            // The mirror turns the cap's triangles clockwise: they still face out, so tell the
            // back-face culling (Draw).
            if (end < 0) glFrontFace(GL_CW);
            glCallList(lists_ + kHemisphere);
            glFrontFace(GL_CCW);
            glPopMatrix();
          }
          glScaled(r, r, len);
          glCallList(lists_ + kCylinder);
          break;
        }
      }
      glPopMatrix();
    }
  }
}

PixelRect SceneRenderer::BodiesBounds(double slope_deg, const std::vector<GeomInfo>& geoms,
                                     const std::vector<BodyInstance>& bodies, const Camera& camera, int width,
                                     int height) const {
  const PixelRect whole{0, 0, width, height};
  const Eigen::Matrix3d to_display = SlopeToDisplay(slope_deg);
  Eigen::Matrix4d slope = Eigen::Matrix4d::Identity();
  slope.block<3, 3>(0, 0) = to_display;
  const Eigen::Matrix4d view_proj = camera.Projection(double(width) / height) * camera.View() * slope;
  const Eigen::Matrix4d flatten = ShadowMatrix(to_display);
  double x0 = width, y0 = height, x1 = 0, y1 = 0;
  bool behind = false;
  // NOTE: the meshes' own vertices, not the geoms' bounding boxes: the triangles lie within their
  // corners, so the rectangle is as tight as the picture allows (a sphere's box corners reach 1.7
  // radii out, and the flattened corners of a box stretch its shadow further): fewer multisampled
  // pixels for the same picture (docs/benchmarks.md, "session 6").
  auto add = [&](const Eigen::Matrix4d& model, const Eigen::Vector3d& v) {
    const Eigen::Vector4d point = model * v.homogeneous();
    for (const Eigen::Vector4d& p : {point, Eigen::Vector4d(flatten * point)}) {
      const Eigen::Vector4d clip = view_proj * p;
      if (clip.w() < camera.near_plane) behind = true;
      x0 = std::min(x0, (clip.x() / clip.w() + 1) / 2 * width);
      x1 = std::max(x1, (clip.x() / clip.w() + 1) / 2 * width);
      y0 = std::min(y0, (1 - clip.y() / clip.w()) / 2 * height);
      y1 = std::max(y1, (1 - clip.y() / clip.w()) / 2 * height);
    }
  };
  for (const BodyInstance& body : bodies) {
    for (const GeomInfo& g : geoms) {
      const auto part = static_cast<std::size_t>(g.part);
      if (part >= body.poses.size()) continue;
      const Pose& pose = body.poses[part];
      // As DrawBodies places the unit meshes.
      const Eigen::Matrix4d model = Transform(pose.position, pose.rotation) * Transform(g.offset, g.rotation);
      switch (g.shape) {
        case GeomInfo::Shape::kBox:
          for (int c = 0; c < 8; ++c) {
            add(model, Eigen::Vector3d((c & 1 ? 0.5 : -0.5) * g.size.x(), (c & 2 ? 0.5 : -0.5) * g.size.y(),
                                       (c & 4 ? 0.5 : -0.5) * g.size.z()));
          }
          break;
        case GeomInfo::Shape::kSphere:
          for (const Eigen::Vector3d& v : SphereVertices(false)) add(model, v * g.size.x());
          break;
        case GeomInfo::Shape::kCapsule: {
          // Two caps; the cylinder's vertices are their equators.
          const double r = g.size.x(), len = g.size.y();
          for (double end : {-0.5, 0.5}) {
            for (const Eigen::Vector3d& v : SphereVertices(true)) {
              add(model, Eigen::Vector3d(r * v.x(), r * v.y(), end * len + (end > 0 ? r : -r) * v.z()));
            }
          }
          break;
        }
      }
      if (behind) return whole;  // reaches behind the camera
    }
  }
  constexpr int kPad = 3;
  const int left = std::max(0, int(std::floor(x0)) - kPad), top = std::max(0, int(std::floor(y0)) - kPad);
  const int right = std::min(width, int(std::ceil(x1)) + kPad), bottom = std::min(height, int(std::ceil(y1)) + kPad);
  if (right <= left || bottom <= top) return {0, 0, 0, 0};
  return {left, top, right - left, bottom - top};
}

void SceneRenderer::Draw(double slope_deg, const std::vector<GeomInfo>& geoms, const std::vector<BodyInstance>& bodies,
                         const Camera& camera, int width, int height, const PixelRect* window,
                         const PixelRect* scissor) const {
  const Eigen::Matrix4d to_window = WindowMatrix(window, width, height);
  // The scissor in force (GL's window coordinates, rows from the bottom of the viewport).
  PixelRect gl_scissor{0, 0, window ? window->width : width, window ? window->height : height};
  if (!window && scissor) gl_scissor = {scissor->x, height - scissor->y - scissor->height, scissor->width, scissor->height};
  if (window) {
    // The scissor keeps the clear to the window: the buffer may be larger.
    glViewport(0, 0, window->width, window->height);
    glScissor(0, 0, window->width, window->height);
    glEnable(GL_SCISSOR_TEST);
  } else if (scissor) {
    // GL's scissor counts rows from the bottom.
    glViewport(0, 0, width, height);
    glScissor(scissor->x, height - scissor->y - scissor->height, scissor->width, scissor->height);
    glEnable(GL_SCISSOR_TEST);
  } else {
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
  }
  // NOTE: without bodies nothing is hidden but the sky behind the incline, so the sky is drawn
  // first and the incline over it with no depth buffer: the same pixels (the incline's coverage
  // does not depend on the depth test) for no depth clear, read or write, a quarter of the plain
  // pass's time on llvmpipe (docs/benchmarks.md, "session 6").
  const bool depthless = bodies.empty() && style_.depthless_background;
  glClearStencil(0);
  // NOTE: no colour clear: the incline and the sky cover every pixel, and a multisampled clear
  // is a large memset on llvmpipe.
  if (!depthless) glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(Eigen::Matrix4d(to_window * camera.Projection(double(width) / height)).data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(camera.View().data());
  if (depthless) {
    glDisable(GL_DEPTH_TEST);
  } else {
    glEnable(GL_DEPTH_TEST);
  }
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);

  // Lighting, fixed in the display frame (set after the view matrix).
  const GLfloat light_pos[] = {float(kLightFrom.x()), float(kLightFrom.y()), float(kLightFrom.z()), 0};
  const GLfloat diffuse[] = {0.78f, 0.78f, 0.75f, 1}, ambient[] = {0.34f, 0.35f, 0.38f, 1};
  const GLfloat specular[] = {0.35f, 0.35f, 0.35f, 1}, none[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_LIGHT0);
  // A weak fill light from downhill, so the side facing a front camera is not black.
  const GLfloat fill_pos[] = {0.8f, 0.3f, 0.4f, 0}, fill[] = {0.28f, 0.28f, 0.30f, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightfv(GL_LIGHT1, GL_AMBIENT, none);
  glEnable(GL_LIGHT1);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

  if (style_.fog) {
    const GLfloat fog[] = {style_.sky_horizon[0], style_.sky_horizon[1], style_.sky_horizon[2], 1};
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, fog);
    glFogf(GL_FOG_START, 10.0f);
    glFogf(GL_FOG_END, 28.0f);
    glEnable(GL_FOG);
  }

  // Everything below is drawn in the slope frame.
  const Eigen::Matrix3d to_display = SlopeToDisplay(slope_deg);
  Eigen::Matrix4d slope = Eigen::Matrix4d::Identity();
  slope.block<3, 3>(0, 0) = to_display;
  MultMatrix(slope);

  // The incline, moved in whole checker periods to stay under the camera's target.
  const Eigen::Vector3d target = to_display.transpose() * camera.target;
  const double period = 2 * style_.tile;
  const Eigen::Vector3d shift(std::round(target.x() / period) * period, std::round(target.y() / period) * period, 0);
  auto draw_incline = [&] {
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
    glPushMatrix();
    glTranslated(shift.x(), shift.y(), 0);
    if (checker_program_) {
      glUseProgram(checker_program_);
      glCallList(lists_ + kIncline);
      glUseProgram(0);
    } else {
      glBindTexture(GL_TEXTURE_2D, checker_);
      glEnable(GL_TEXTURE_2D);
      glCallList(lists_ + kIncline);
      glDisable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, 0);
    }
    glPopMatrix();
  };
  auto draw_sky = [&] {
    // NOTE: only in the rows where the incline may leave a pixel uncovered: elsewhere the sky's
    // depth test fails on every pixel (or, without depth, the incline covers it), but llvmpipe still
    // rasterises them (about 0.6 ms a 720p frame). A scissor leaves the pixels it keeps as they were.
    const double hx = kPatchX * style_.tile, hy = kPatchY * style_.tile;
    const std::array<Eigen::Vector3d, 4> corners{shift + Eigen::Vector3d(-hx, -hy, 0), shift + Eigen::Vector3d(hx, -hy, 0),
                                                 shift + Eigen::Vector3d(hx, hy, 0), shift + Eigen::Vector3d(-hx, hy, 0)};
    const Eigen::Matrix4d clip_from_slope = camera.Projection(double(width) / height) * camera.View() * slope;
    const auto [first, last] =
        style_.sky_where_uncovered ? UncoveredRows(clip_from_slope, corners, width, height) : std::pair{0, height};
    // The rows in the viewport's GL coordinates (from its bottom), cut to the scissor in force.
    const int top = window ? window->y : 0, viewport_height = window ? window->height : height;
    const int gl_lo = std::max(gl_scissor.y, viewport_height - (last - top));
    const int gl_hi = std::min(gl_scissor.y + gl_scissor.height, viewport_height - (first - top));
    if (gl_hi > gl_lo) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(gl_scissor.x, gl_lo, gl_scissor.width, gl_hi - gl_lo);
      DrawSky(style_, to_window);
    }
    glScissor(gl_scissor.x, gl_scissor.y, gl_scissor.width, gl_scissor.height);
    if (!window && !scissor) glDisable(GL_SCISSOR_TEST);
  };
  if (depthless) {
    draw_sky();
    draw_incline();
    glDisable(GL_FOG);
    return;
  }
  draw_incline();
  draw_sky();

  // NOTE: the bodies' meshes are closed and wound counter-clockwise seen from outside, so their
  // back faces are always hidden: culling them halves the triangles of the multisampled pass (its
  // costliest part after the samples, docs/benchmarks.md) and leaves the picture as it was, but
  // for a few pixels a frame where a back face used to show through a seam between two meshes.
  // A flattened shadow keeps the triangles that face the light, which cover the same outline.
  if (style_.cull_back_faces) glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);

  // Shadows: each body flattened onto the incline along the light, lifted 2 mm against z-fighting;
  // the stencil lets each pixel darken once however many parts overlap.
  const Eigen::Matrix4d flatten = ShadowMatrix(to_display);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glDepthMask(GL_FALSE);
  glColor4f(0, 0, 0, style_.shadow_alpha);
  glPushMatrix();
  MultMatrix(flatten);
  DrawBodies(geoms, bodies, /*shadow=*/true);
  glPopMatrix();
  glDepthMask(GL_TRUE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);

  // The bodies.
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
  DrawBodies(geoms, bodies, /*shadow=*/false);
  glDisable(GL_CULL_FACE);
  glDisable(GL_FOG);
}

}  // namespace pdw::render
