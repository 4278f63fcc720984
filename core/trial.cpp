#include "core/trial.h"

#include <cmath>

#include "core/data_path.h"
#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

fs::path ExistingFile(const Json& object, const std::string& field, const fs::path& dir, const std::string& file) {
  const fs::path relative = RequireString(object, field, file);
  const fs::path path = relative.is_absolute() ? relative : dir / relative;
  if (!fs::is_regular_file(path))
    throw InputError(file, "field '" + field + "'", "names " + path.string() + ", which does not exist",
                     "fix the path (relative to the trial file)");
  return path;
}

std::optional<fs::path> OptionalFile(const Json& object, const std::string& field, const fs::path& dir,
                                     const std::string& file) {
  if (!object.contains(field) || object.at(field).is_null()) return std::nullopt;
  return ExistingFile(object, field, dir, file);
}

fs::path Relative(const fs::path& path, const fs::path& dir) {
  return fs::relative(fs::absolute(path), fs::absolute(dir));
}

}  // namespace

Trial LoadTrial(const fs::path& path) {
  const std::string file = path.string();
  Trial trial;
  trial.path = path;
  trial.dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  trial.raw = ReadJsonFile(path);
  const Json& json = trial.raw;
  if (!json.is_object()) throw InputError(file, "", "must be a JSON object");

  // A numbered image sequence may be named by a printf pattern (frames/img_%05d.tif): its folder must exist.
  const bool pattern = json.contains("video") && json.at("video").is_string() &&
                       fs::path(json.at("video").get<std::string>()).filename().string().find('%') != std::string::npos &&
                       fs::is_directory((trial.dir / json.at("video").get<std::string>()).parent_path());
  trial.video = pattern ? std::optional<fs::path>(trial.dir / json.at("video").get<std::string>()) : OptionalFile(json, "video", trial.dir, file);
  trial.fps = OptionalNumber(json, "fps", 240, file);
  if (trial.fps < 1 || trial.fps > 100000) throw InputError(file, "field 'fps'", "must be between 1 and 100000", "e.g. 240");
  trial.trigger_latency = OptionalNumber(json, "trigger_latency", 0, file);
  if (std::abs(trial.trigger_latency) >= 1) throw InputError(file, "field 'trigger_latency'", "must be in seconds, |latency| < 1");

  if (json.contains("calibration")) {
    const Json& c = json.at("calibration");
    CalibrationSource& calib = trial.calibration;
    calib.image = OptionalFile(c, "image", trial.dir, file);
    calib.points = OptionalFile(c, "points", trial.dir, file);
    calib.file = OptionalFile(c, "file", trial.dir, file);
    calib.intrinsics = OptionalFile(c, "intrinsics", trial.dir, file);
    if (c.contains("origin_px")) {
      const Json& o = c.at("origin_px");
      if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number() || !std::isfinite(o[0].get<double>()) ||
          !std::isfinite(o[1].get<double>()))
        throw InputError(file, "field 'calibration.origin_px'", "must be [u, v] in pixels");
      calib.origin_px = Eigen::Vector2d(o[0].get<double>(), o[1].get<double>());
    }
    calib.rotation_deg = OptionalNumber(c, "rotation_deg", 0, file);
    calib.tag_size = OptionalNumber(c, "tag_size", calib.tag_size, file);
    calib.frame_size = OptionalNumber(c, "frame_size", calib.frame_size, file);
    calib.plane_offset = OptionalNumber(c, "plane_offset", 0, file);
  }

  if (json.contains("force") && !json.at("force").is_null()) {
    const Json& f = json.at("force");
    ForceSource force;
    force.file = ExistingFile(f, "file", trial.dir, file);
    force.sample_rate = OptionalNumber(f, "sample_rate", 0, file);
    if (force.sample_rate < 0) throw InputError(file, "field 'force.sample_rate'", "must be positive (Hz)");
    force.protocol = OptionalString(f, "protocol", force.protocol, file);
    WithJsonFileContext(file, "field 'force.columns' or 'force.factors'", [&] {
      if (f.contains("columns")) force.columns = f.at("columns").get<std::map<std::string, std::string>>();
      if (f.contains("factors")) force.factors = f.at("factors").get<std::map<std::string, double>>();
    });
    for (const auto& [name, factor] : force.factors)
      if (!std::isfinite(factor)) throw InputError(file, "field 'force.factors." + name + "'", "is not finite");
    trial.force = force;
  }

  if (!json.contains("athlete")) throw InputError(file, "field 'athlete'", "is missing", "add the athlete inline or as a file name");
  if (json.at("athlete").is_string()) {
    const fs::path athlete_path = ExistingFile(json, "athlete", trial.dir, file);
    trial.athlete = LoadAthlete(athlete_path);
  } else {
    trial.athlete = ParseAthlete(json.at("athlete"), trial.dir, file);
  }

  const std::string hill = OptionalString(json, "hill", "hakuba_k90_takeoff", file);
  const fs::path local = trial.dir / hill;
  trial.hill = fs::is_regular_file(local) ? local : ResolveDataFile(hill, "hills");
  trial.landmarks = OptionalFile(json, "landmarks", trial.dir, file);
  trial.auto_seeds = json.contains("seeds") && json.at("seeds") == "auto";
  if (json.contains("calibration") && !json.at("calibration").is_object())
    throw InputError(file, "field 'calibration'", "must be an object", "see docs/ for the trial file");
  if (!trial.auto_seeds) trial.seeds = OptionalFile(json, "seeds", trial.dir, file);
  return trial;
}

Json TrialToJson(const Trial& trial, const fs::path& dir) {
  Json json = trial.raw.is_object() ? trial.raw : Json::object();
  if (trial.video) json["video"] = Relative(*trial.video, dir).string();
  json["fps"] = trial.fps;
  json["trigger_latency"] = trial.trigger_latency;
  Json calib = json.value("calibration", Json::object());
  const CalibrationSource& c = trial.calibration;
  if (c.image) calib["image"] = Relative(*c.image, dir).string();
  if (c.points) calib["points"] = Relative(*c.points, dir).string();
  if (c.file) calib["file"] = Relative(*c.file, dir).string();
  if (c.intrinsics) calib["intrinsics"] = Relative(*c.intrinsics, dir).string();
  if (c.origin_px) calib["origin_px"] = {c.origin_px->x(), c.origin_px->y()};
  calib["rotation_deg"] = c.rotation_deg;
  calib["tag_size"] = c.tag_size;
  calib["frame_size"] = c.frame_size;
  calib["plane_offset"] = c.plane_offset;
  json["calibration"] = calib;
  if (trial.force) {
    json["force"] = {{"file", Relative(trial.force->file, dir).string()},
                     {"sample_rate", trial.force->sample_rate},
                     {"protocol", trial.force->protocol},
                     {"columns", trial.force->columns},
                     {"factors", trial.force->factors}};
  }
  json["athlete"] = AthleteToJson(trial.athlete);
  json["hill"] = trial.hill.stem().string();
  if (trial.landmarks) json["landmarks"] = Relative(*trial.landmarks, dir).string();
  if (trial.seeds) json["seeds"] = Relative(*trial.seeds, dir).string();
  if (trial.auto_seeds) json["seeds"] = "auto";
  return json;
}

}  // namespace skjump
