#include "analysis/trial_label.h"

#include <chrono>
#include <ctime>

namespace fs = std::filesystem;

namespace skjump {
namespace {

std::string TextField(const Json& object, const char* key) {
  return object.is_object() && object.contains(key) && object.at(key).is_string() ? object.at(key).get<std::string>() : "";
}

std::string FileTimeUtc(const fs::path& path) {
  std::error_code ec;
  const auto written = fs::last_write_time(path, ec);
  if (ec) return "";
  const auto system = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      written - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  const std::time_t seconds = std::chrono::system_clock::to_time_t(system);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &utc);
  return text;
}

std::string RecordingTime(const Trial& trial) {
  if (std::string recorded = TextField(trial.raw, "recorded"); !recorded.empty()) return recorded;
  if (trial.raw.is_object() && trial.raw.contains("session"))
    if (std::string date = TextField(trial.raw.at("session"), "date"); !date.empty()) return date;
  return trial.video ? FileTimeUtc(*trial.video) : "";
}

}  // namespace

std::string TrialLabel(const Trial& trial, const std::string& given) {
  std::string label = given;
  if (label.empty()) {
    label = trial.path.stem().string();
    if ((label == "trial" || label.empty()) && !trial.dir.filename().empty()) label = trial.dir.filename().string();
    if (const std::string time = RecordingTime(trial); !time.empty()) label += (label.empty() ? "" : " ") + time;
  }
  for (char& c : label)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return label;
}

}  // namespace skjump
