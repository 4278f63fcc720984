#include "synth/scene_style.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "core/string_printf.h"

namespace skjump {
namespace {

// Independent streams per aspect, so that adding an aspect does not move the others.
std::mt19937_64 Stream(uint64_t seed, uint64_t aspect) { return std::mt19937_64(seed * 0x9E3779B97F4A7C15ULL + aspect); }

double Uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
bool Chance(std::mt19937_64& rng, double p) { return Uniform(rng, 0, 1) < p; }
template <typename T>
const T& Pick(std::mt19937_64& rng, const std::vector<T>& items) {
  return items[std::uniform_int_distribution<size_t>(0, items.size() - 1)(rng)];
}

cv::Vec3b Scaled(const cv::Vec3b& c, double f) {
  return cv::Vec3b(cv::saturate_cast<uchar>(c[0] * f), cv::saturate_cast<uchar>(c[1] * f), cv::saturate_cast<uchar>(c[2] * f));
}

// A suit of one base colour: limbs in slightly different shades, as seams and folds do.
AthleteLook Suit(const std::string& word, const cv::Vec3b& base, const cv::Vec3b& helmet, const cv::Vec3b& glove) {
  AthleteLook look;
  look.suit = word;
  look.trunk = base;
  look.thigh = Scaled(base, 1.12);
  look.shank = Scaled(base, 0.92);
  look.arm = Scaled(base, 0.85);
  look.neck = Scaled(base, 1.05);
  look.helmet = helmet;
  look.glove = glove;
  return look;
}

AthleteLook DarkSuit() { return Suit("dark", {38, 28, 24}, {30, 30, 30}, {20, 20, 20}); }
AthleteLook LightSuit() { return Suit("light", {235, 238, 240}, {240, 240, 240}, {230, 230, 230}); }

void Clutter(SceneStyle& s, uint64_t seed) {
  auto rng = Stream(seed, 1);
  s.custom_sky = true;
  s.sky_top = cv::Vec3f(static_cast<float>(Uniform(rng, 120, 230)), static_cast<float>(Uniform(rng, 110, 190)),
                        static_cast<float>(Uniform(rng, 60, 160)));
  s.sky_bottom = cv::Vec3f(static_cast<float>(Uniform(rng, 190, 250)), static_cast<float>(Uniform(rng, 190, 245)),
                           static_cast<float>(Uniform(rng, 170, 240)));
  s.tree_texture = true;
  s.fence_posts = 24;
  s.boards = 6;
  s.spectators = 30;
  s.grooves = true;
  s.lip = true;
  s.shadows = true;
  s.layout_seed = seed;
}

void DrawRandom(SceneStyle& s, uint64_t seed) {
  auto bg = Stream(seed, 2);
  if (Chance(bg, 0.75)) {
    Clutter(s, seed);
    // Each element present or not.
    s.tree_texture = Chance(bg, 0.7);
    s.fence_posts = Chance(bg, 0.6) ? static_cast<int>(Uniform(bg, 8, 40)) : 0;
    s.boards = Chance(bg, 0.6) ? static_cast<int>(Uniform(bg, 2, 10)) : 0;
    s.spectators = Chance(bg, 0.5) ? static_cast<int>(Uniform(bg, 10, 60)) : 0;
    s.grooves = Chance(bg, 0.6);
    s.lip = Chance(bg, 0.6);
    s.shadows = Chance(bg, 0.5);
  }
  auto light = Stream(seed, 3);
  if (Chance(light, 0.45)) {
    s.flicker_depth = Uniform(light, 0.02, 0.15);
    s.flicker_hz = Chance(light, 0.5) ? 100 : 120;
    s.flicker_phase = Uniform(light, 0, 2 * M_PI);
  }
  if (Chance(light, 0.3)) {
    s.cloud_depth = Uniform(light, 0.1, 0.4);
    s.cloud_centre = Uniform(light, 0.2, 0.8);
    s.cloud_width = Uniform(light, 0.2, 0.6);
  }
  auto cam = Stream(seed, 4);
  s.shake_px = Chance(cam, 0.5) ? Uniform(cam, 0.1, 1.0) : 0.0;
  s.distance_m = Uniform(cam, 6, 15);
  s.zoom = Uniform(cam, 0.9, 1.15);
  s.roll_deg = Uniform(cam, -3, 3);
  auto look = Stream(seed, 5);
  const std::vector<cv::Vec3b> helmets = {{30, 30, 30}, {240, 240, 240}, {140, 50, 25}, {20, 180, 230}, {40, 40, 190}};
  const cv::Vec3b helmet = Pick(look, helmets), glove = Pick(look, helmets);
  switch (std::uniform_int_distribution<int>(0, 4)(look)) {
    case 0: break;  // the original red suit
    case 1: s.look = DarkSuit(); break;
    case 2: s.look = LightSuit(); break;
    case 3: s.look = Suit("blue", {170, 90, 30}, helmet, glove); break;
    default: s.look = Suit("green", {60, 140, 40}, helmet, glove); break;
  }
  s.look.helmet = helmet;
  s.look.glove = glove;
  auto sensor = Stream(seed, 6);
  const std::vector<MarkerStyle> styles = {MarkerStyle::kNone, MarkerStyle::kDisc, MarkerStyle::kWhite, MarkerStyle::kRings,
                                           MarkerStyle::kTape};
  s.markers = Pick(sensor, styles);
  s.noise = Uniform(sensor, 1, 8);
  s.exposure_s = 1.0 / std::exp(Uniform(sensor, std::log(250.0), std::log(2000.0)));
  if (Chance(sensor, 0.5)) {
    s.codec = "h264";
    s.crf = static_cast<int>(Uniform(sensor, 22, 31));
  }
  s.fps = Pick(sensor, std::vector<double>{120, 240, 240, 500, 1000});
  const std::vector<std::pair<int, int>> sizes = {{640, 480}, {800, 600}, {1024, 768}, {1280, 720}, {1280, 1024}, {1920, 1080}};
  const auto& size = Pick(sensor, sizes);
  s.width = size.first;
  s.height = size.second;
}

std::string ExposureFamily(double e) {
  if (e <= 0) return "none";
  if (e < 1.0 / 1000 - 1e-9) return "1/2000-1/1000 s";
  if (e < 1.0 / 500 - 1e-9) return "1/1000-1/500 s";
  return "1/500-1/250 s";
}

}  // namespace

const std::vector<std::string>& MarkerStyleNames() {
  static const std::vector<std::string> names = {"none", "disc", "white", "rings", "tape"};
  return names;
}

MarkerStyle MarkerStyleByName(const std::string& name) {
  const auto& names = MarkerStyleNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw UsageError("--markers must be on, off, none, disc, white, rings or tape, not '" + name + "'");
  return static_cast<MarkerStyle>(it - names.begin());
}

std::string MarkerStyleName(MarkerStyle style) { return MarkerStyleNames()[static_cast<size_t>(style)]; }

double SceneStyle::LightGain(double t, double duration, double exposure) const {
  double gain = 1;
  if (flicker_depth > 0) {
    // The exposure averages the sinusoid: its amplitude shrinks by sinc(pi f e).
    const double x = M_PI * flicker_hz * exposure;
    const double average = x > 1e-9 ? std::sin(x) / x : 1.0;
    gain *= 1 + flicker_depth * average * std::cos(2 * M_PI * flicker_hz * t + flicker_phase);
  }
  if (cloud_depth > 0 && duration > 0) {
    const double z = (t / duration - cloud_centre) / (0.5 * cloud_width);
    gain *= 1 - cloud_depth * std::exp(-0.5 * z * z);
  }
  return gain;
}

Eigen::Vector2d SceneStyle::Shake(int n, double fps) const {
  if (shake_px <= 0) return Eigen::Vector2d::Zero();
  // Two vibration modes per axis (8-40 Hz, a mast's and a tripod's), amplitudes summing to the peak.
  auto rng = Stream(layout_seed, 7);
  const double t = n / fps;
  Eigen::Vector2d d;
  for (int axis = 0; axis < 2; ++axis) {
    const double f1 = Uniform(rng, 8, 20), f2 = Uniform(rng, 20, 40), p1 = Uniform(rng, 0, 6.3), p2 = Uniform(rng, 0, 6.3);
    d[axis] = shake_px * (0.65 * std::sin(2 * M_PI * f1 * t + p1) + 0.35 * std::sin(2 * M_PI * f2 * t + p2)) / std::sqrt(2.0);
  }
  return d;  // |d| <= shake_px
}

const std::vector<std::string>& SceneNames() {
  static const std::vector<std::string> names = {"plain", "cluttered", "dark_suit", "light_suit", "flicker", "cloud",
                                                 "shake", "h264",  "far",       "hard",       "random"};
  return names;
}

SceneStyle SceneStyleFor(const std::string& name, uint64_t seed) {
  SceneStyle s;
  s.name = name;
  s.layout_seed = seed;
  if (name == "plain") return s;
  if (name == "cluttered") {
    Clutter(s, seed);
  } else if (name == "dark_suit") {
    s.look = DarkSuit();
  } else if (name == "light_suit") {
    s.look = LightSuit();
  } else if (name == "flicker") {
    s.flicker_depth = 0.10;
    s.flicker_hz = 100;
  } else if (name == "cloud") {
    s.cloud_depth = 0.35;
  } else if (name == "shake") {
    s.shake_px = 1.0;
  } else if (name == "h264") {
    s.codec = "h264";
    s.crf = 28;
  } else if (name == "far") {
    s.distance_m = 15;
    s.zoom = 0.85;
  } else if (name == "hard") {  // the cluttered outside recording of issue 15
    Clutter(s, seed);
    s.look = DarkSuit();
    s.flicker_depth = 0.10;
    s.shake_px = 0.5;
    s.codec = "h264";
    s.crf = 26;
  } else if (name == "random") {
    DrawRandom(s, seed);
  } else {
    std::string list;
    for (const auto& n : SceneNames()) list += (list.empty() ? "" : ", ") + n;
    throw UsageError("--scene must be one of " + list + ", not '" + name + "'");
  }
  return s;
}

Json SceneStyleJson(const SceneStyle& s) {
  auto colour = [](const cv::Vec3b& c) { return Json::array({c[2], c[1], c[0]}); };  // RGB
  std::string light = "steady";
  if (s.flicker_depth > 0 && s.cloud_depth > 0) light = "flicker+cloud";
  else if (s.flicker_depth > 0) light = "flicker";
  else if (s.cloud_depth > 0) light = "cloud";
  const std::string shake = s.shake_px <= 0 ? "none" : s.shake_px <= 0.5 ? "<=0.5 px" : "0.5-1 px";
  Json family = {{"background", s.HasClutter() ? "cluttered" : "plain"},
                 {"light", light},
                 {"blur", ExposureFamily(s.exposure_s)},
                 {"fps", StringPrintf("%g", s.fps)},
                 {"size", std::to_string(s.width) + "x" + std::to_string(s.height)},
                 {"side", "right"},
                 {"markers", MarkerStyleName(s.markers)},
                 {"suit", s.look.suit},
                 {"codec", s.codec.empty() ? "mjpeg" : "h264"},
                 {"shake", shake}};
  return {{"name", s.name},
          {"layout_seed", s.layout_seed},
          {"family", family},
          {"background",
           {{"sky_top_rgb", s.custom_sky ? Json::array({s.sky_top[2], s.sky_top[1], s.sky_top[0]}) : Json(nullptr)},
            {"tree_texture", s.tree_texture}, {"fence_posts", s.fence_posts}, {"boards", s.boards},
            {"spectators", s.spectators}, {"grooves", s.grooves}, {"lip", s.lip}, {"shadows", s.shadows}}},
          {"light",
           {{"flicker_depth", s.flicker_depth}, {"flicker_hz", s.flicker_hz}, {"flicker_phase_rad", s.flicker_phase},
            {"cloud_depth", s.cloud_depth}, {"cloud_centre", s.cloud_centre}, {"cloud_width", s.cloud_width}}},
          {"camera",
           {{"shake_px", s.shake_px}, {"distance_m", s.distance_m}, {"zoom", s.zoom}, {"roll_deg", s.roll_deg}}},
          {"athlete",
           {{"suit", s.look.suit}, {"trunk_rgb", colour(s.look.trunk)}, {"helmet_rgb", colour(s.look.helmet)},
            {"glove_rgb", colour(s.look.glove)}}},
          {"markers", MarkerStyleName(s.markers)},
          {"noise", s.noise},
          {"exposure_s", s.exposure_s},
          {"codec", s.codec.empty() ? "mjpeg" : "h264"},
          {"crf", s.crf},
          {"fps", s.fps},
          {"width", s.width},
          {"height", s.height}};
}

}  // namespace skjump
