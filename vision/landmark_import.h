#pragma once
// Landmarks digitised elsewhere, brought into skjump's landmark series (pixels, docs/file_formats.md §4).
//
// DeepLabCut CSV: header rows `scorer`, optionally `individuals` (multi-animal projects),
// `bodyparts` and `coords` (x, y, likelihood per body part), then one row per frame whose first
// cell is the frame index (or, for labelled-data files, an image path whose last number is
// taken as the frame). DeepLabCut's x, y are image pixels with pixel centres at integers, as
// skjump's u, v; likelihood becomes the quality q.
//
// Plain point files: one CSV per landmark with columns `frame,x,y` and optionally
// `likelihood` or `q` (quality).
//
// Names: a map from the file's names (DeepLabCut body parts) to skjump's landmark names.
// Body parts already named like a landmark need no entry; others without an entry are skipped
// and listed in `skipped`.
#include <map>
#include <string>
#include <vector>

#include "core/landmarks.h"

namespace skjump {

struct ImportedLandmarks {
  LandmarkSeries series;              // pixels
  std::vector<std::string> skipped;   // body parts without a landmark name
};

// `individual`: for multi-animal files, which individual (empty = the first).
ImportedLandmarks ReadDeepLabCutCsv(const std::string& path, const std::map<std::string, std::string>& name_map,
                                    const std::string& individual = "");

// `files`: landmark name -> path of its `frame,x,y[,likelihood|q]` CSV.
LandmarkSeries ReadPointCsvs(const std::map<std::string, std::string>& files);

// Parses "a=b,c=d" (or repeated "a=b" items) into a map; throws UsageError on a bad item.
std::map<std::string, std::string> ParseNameMap(const std::vector<std::string>& items);

}  // namespace skjump
