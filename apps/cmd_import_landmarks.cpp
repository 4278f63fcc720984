// skjump import-landmarks: landmarks digitised elsewhere (DeepLabCut CSV, or one frame,x,y CSV
// per point) written as a skjump landmark file (docs/file_formats.md §4), optionally with metres.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "calib/plane_calibration.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "vision/landmark_file.h"
#include "vision/landmark_import.h"

namespace skjump::apps {
namespace {

struct ImportOptions {
  std::string dlc, out, calib, individual;
  std::vector<std::string> map, points;
  int frame_offset = 0;
  bool json = false, force = false;
};

// --point items: NAME=FILE, or FILE alone, named by its stem through the name map (or the stem
// itself when it is a landmark name), e.g. RKnee.csv with --map RKnee=knee.
std::map<std::string, std::string> PointFiles(const std::vector<std::string>& items,
                                              const std::map<std::string, std::string>& name_map) {
  std::map<std::string, std::string> files;
  for (const auto& item : items) {
    std::stringstream stream(item);
    std::string one;
    while (std::getline(stream, one, ',')) {
      if (one.empty()) continue;
      std::string name, file;
      const auto eq = one.find('=');
      if (eq != std::string::npos) {
        name = one.substr(0, eq);
        file = one.substr(eq + 1);
        if (name.empty() || file.empty()) throw UsageError("--point item '" + one + "' is not of the form NAME=FILE or FILE");
      } else {
        file = one;
        const std::string stem = std::filesystem::path(file).stem().string();
        const auto it = name_map.find(stem);
        name = it != name_map.end() ? it->second : stem;
        if (!IsStandardLandmark(name))
          throw InputError(file, "", "'" + stem + "' (the file's name) is not a landmark name",
                           "map it, e.g. --map " + stem + "=knee, or name it with --point knee=" + file);
      }
      if (files.count(name))
        throw UsageError("two point files for " + name + ": " + files[name] + " and " + file);
      files[name] = file;
    }
  }
  return files;
}

void Run(const ImportOptions& o) {
  if (o.dlc.empty() == o.points.empty())
    throw UsageError("give either a DeepLabCut CSV (--dlc FILE) or per-point files (--point NAME=FILE ...), not both");
  CheckWritable(o.out, o.force);
  std::optional<PlaneCalibration> calibration;
  if (!o.calib.empty()) calibration = PlaneCalibration::Load(o.calib);
  LandmarkSeries series;
  std::vector<std::string> skipped;
  std::string source;
  if (!o.dlc.empty()) {
    ImportedLandmarks imported = ReadDeepLabCutCsv(o.dlc, ParseNameMap(o.map), o.individual);
    series = std::move(imported.series);
    skipped = imported.skipped;
    source = o.dlc;
  } else {
    series = ReadPointCsvs(PointFiles(o.points, ParseNameMap(o.map)));
    source = "point files";
  }
  for (int& frame : series.frames) frame += o.frame_offset;
  if (!series.frames.empty() && series.frames.front() < 0)
    throw UsageError("--frame-offset makes frame numbers negative");
  WriteFileAtomically(o.out, LandmarkFileText(series, calibration ? &*calibration : nullptr), o.force);
  Json counts = Json::object();
  for (size_t i = 0; i < series.names.size(); ++i) {
    int n = 0;
    for (const auto& p : series.points[i]) n += p.allFinite();
    counts[series.names[i]] = n;
  }
  if (o.json) {
    std::cout << DumpJson({{"source", source}, {"out", o.out}, {"frames", series.rows()}, {"points", counts},
                           {"skipped", skipped}, {"units", calibration ? "px+m" : "px"}});
    return;
  }
  std::printf("imported %zu frames from %s\n", series.rows(), source.c_str());
  for (const auto& [name, n] : counts.items()) std::printf("  %-9s %d points\n", name.c_str(), n.get<int>());
  if (!skipped.empty()) {
    std::printf("skipped body parts without a landmark name:");
    for (const auto& s : skipped) std::printf(" %s", s.c_str());
    std::printf(" (map them with --map PART=landmark)\n");
  }
  std::printf("written %s\n", o.out.c_str());
}

}  // namespace

void AddImportLandmarksCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("import-landmarks",
                                 "Convert DeepLabCut CSV or per-point frame,x,y CSVs into a skjump landmark file");
  auto o = std::make_shared<ImportOptions>();
  cmd->add_option("--dlc", o->dlc, "DeepLabCut CSV (header rows scorer, [individuals,] bodyparts, coords)");
  cmd->add_option("--map", o->map, "Body part (or point file name) to landmark names, e.g. RShoulder=shoulder,RHip=hip "
                                   "(parts already named like a landmark need none)");
  cmd->add_option("--individual", o->individual, "Multi-animal DeepLabCut: which individual (default: the first)");
  cmd->add_option("--point", o->points, "Per-point CSV with columns frame,x,y[,likelihood|q]: NAME=FILE, or FILE named by its stem "
                                       "through --map (repeatable)");
  cmd->add_option("--frame-offset", o->frame_offset, "Added to every frame number (e.g. when the clip was cut)")
      ->check(CLI::Range(-100000000, 100000000));
  cmd->add_option("--calib", o->calib, "calib.json: also write <name>_x,<name>_y in metres");
  cmd->add_option("--out", o->out, "Output landmark file")->required();
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->add_flag("--force", o->force, "Replace an existing output file");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
