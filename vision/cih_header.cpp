#include "vision/cih_header.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/error.h"

namespace skjump {
namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// A whole decimal number (optionally signed) or an InputError naming the field.
long long Integer(const std::string& value, const std::string& file, const std::string& field) {
  size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || Trim(value.substr(used)) != "")
    throw InputError(file, field, "'" + value + "' is not a whole number", "correct the header or re-export it from the camera software");
  return n;
}

double Number(const std::string& value, const std::string& file, const std::string& field) {
  size_t used = 0;
  double x = NAN;
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || !std::isfinite(x))
    throw InputError(file, field, "'" + value + "' is not a number", "correct the header or re-export it from the camera software");
  return x;
}

// Fills and checks a header from key -> value (keys in the .cih spelling).
CihHeader FromFields(const std::map<std::string, std::string>& f, const std::string& file) {
  auto need = [&](const std::string& key) -> const std::string& {
    auto it = f.find(key);
    if (it == f.end() || it->second.empty())
      throw InputError(file, "'" + key + "'", "is missing", "is this the .cih/.cihx the camera software wrote with the .mraw?");
    return it->second;
  };
  auto has = [&](const std::string& key) { return f.count(key) && !f.at(key).empty(); };
  CihHeader h;
  h.fps = Number(need("Record Rate(fps)"), file, "'Record Rate(fps)'");
  const long long width = Integer(need("Image Width"), file, "'Image Width'");
  const long long height = Integer(need("Image Height"), file, "'Image Height'");
  const long long frames = Integer(need("Total Frame"), file, "'Total Frame'");
  const long long bits = Integer(need("Color Bit"), file, "'Color Bit'");
  if (!(h.fps > 0) || h.fps > 1e7) throw InputError(file, "'Record Rate(fps)'", "must be a positive frame rate");
  if (width < 1 || height < 1 || width > 65536 || height > 65536 || width * height > (1LL << 28))
    throw InputError(file, "'Image Width'/'Image Height'", "image size out of range", "correct the header");
  if (frames < 1 || frames > 100000000) throw InputError(file, "'Total Frame'", "must be at least 1", "correct the header");
  h.width = static_cast<int>(width), h.height = static_cast<int>(height), h.frames = static_cast<int>(frames);
  if (has("Start Frame")) {
    const long long start = Integer(f.at("Start Frame"), file, "'Start Frame'");
    if (start < -1000000000 || start > 1000000000) throw InputError(file, "'Start Frame'", "out of range");
    h.start_frame = static_cast<int>(start);
  }
  if (has("Color Type")) h.color_type = f.at("Color Type");
  if (has("Bayer Pattern")) h.bayer = f.at("Bayer Pattern");
  if (has("File Format")) h.file_format = f.at("File Format");
  if (h.color_type != "Mono" && h.color_type != "Color" && h.color_type != "Raw")
    throw InputError(file, "'Color Type'", "'" + h.color_type + "' is not Mono, Color or Raw");
  if (h.bayer != "RGGB" && h.bayer != "GRBG" && h.bayer != "GBRG" && h.bayer != "BGGR")
    throw InputError(file, "'Bayer Pattern'", "'" + h.bayer + "' is not RGGB, GRBG, GBRG or BGGR");
  h.color_bit = static_cast<int>(bits);
  if (bits != 8 && bits != 10 && bits != 12 && bits != 16)
    throw InputError(file, "'Color Bit'", "bit depth " + std::to_string(bits) + " is not one skjump reads (8, 10, 12 or 16 bits per sample)",
                     "save the recording again as 8, 12 or 16-bit MRAW, or as 16-bit TIFF images");
  h.effective_bit = h.color_bit;
  if (has("EffectiveBit Depth")) {
    const long long eff = Integer(f.at("EffectiveBit Depth"), file, "'EffectiveBit Depth'");
    if (eff < 1 || eff > h.color_bit) throw InputError(file, "'EffectiveBit Depth'", "must be between 1 and Color Bit");
    h.effective_bit = static_cast<int>(eff);
  }
  if (has("EffectiveBit Side")) {
    const std::string side = f.at("EffectiveBit Side");
    if (side != "Lower" && side != "Higher") throw InputError(file, "'EffectiveBit Side'", "'" + side + "' is not Lower or Higher");
    h.effective_high = side == "Higher";
  }
  if (h.file_format != "MRaw" && h.file_format != "MRAW" && h.file_format != "mraw")
    throw InputError(file, "'File Format'", "'" + h.file_format + "' is not MRaw", "export the recording as MRAW");
  return h;
}

// Text between <tag> and </tag> inside `xml` from `from`, or "" (first occurrence).
std::string Element(const std::string& xml, const std::string& tag, size_t from = 0, size_t to = std::string::npos) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const size_t a = xml.find(open, from);
  if (a == std::string::npos || a >= to) return "";
  const size_t b = xml.find(close, a + open.size());
  if (b == std::string::npos || b > to) return "";
  return Trim(xml.substr(a + open.size(), b - a - open.size()));
}

// The range of <tag>...</tag> (start of content, end of content), or npos.
std::pair<size_t, size_t> Block(const std::string& xml, const std::string& tag) {
  const size_t a = xml.find("<" + tag + ">");
  if (a == std::string::npos) return {std::string::npos, std::string::npos};
  const size_t b = xml.find("</" + tag + ">", a);
  return {a, b};
}

}  // namespace

CihHeader ParseCih(const std::string& text, const std::string& file) {
  std::map<std::string, std::string> fields;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (Trim(line) == "END") break;
    const size_t colon = line.find(" : ") != std::string::npos ? line.find(" : ") : line.find(':');
    if (colon == std::string::npos || line.rfind('#', 0) == 0) continue;
    const std::string key = Trim(line.substr(0, colon));
    if (!fields.count(key)) fields[key] = Trim(line.substr(colon + (line.compare(colon, 3, " : ") == 0 ? 3 : 1)));
  }
  return FromFields(fields, file);
}

CihHeader ParseCihx(const std::string& text, const std::string& file) {
  const auto [begin, end] = Block(text, "cih");
  if (begin == std::string::npos || end == std::string::npos)
    throw InputError(file, "", "holds no <cih> ... </cih> XML block", "is this the .cihx the camera software wrote with the .mraw?");
  const std::string xml = text.substr(begin, end - begin);
  auto in = [&](const std::string& block, const std::string& tag) {
    const auto [a, b] = Block(xml, block);
    return a == std::string::npos ? std::string() : Element(xml, tag, a, b);
  };
  std::map<std::string, std::string> f;
  f["Record Rate(fps)"] = in("recordInfo", "recordRate");
  f["Total Frame"] = in("frameInfo", "totalFrame");
  f["Start Frame"] = in("frameInfo", "startFrame");
  f["Image Width"] = in("resolution", "width");
  f["Image Height"] = in("resolution", "height");
  f["Color Type"] = in("colorInfo", "type");
  f["Color Bit"] = in("colorInfo", "bit");
  f["Bayer Pattern"] = in("colorInfo", "bayerPattern");
  f["EffectiveBit Depth"] = in("effectiveBit", "depth");
  f["EffectiveBit Side"] = in("effectiveBit", "side");
  f["File Format"] = in("imageFileInfo", "fileFormat");
  return FromFields(f, file);
}

std::string CihText(const CihHeader& h) {
  std::ostringstream out;
  out << "#Camera Information Header\n"
      << "Record Rate(fps) : " << h.fps << "\n"
      << "Total Frame : " << h.frames << "\n"
      << "Original Total Frame : " << h.frames << "\n"
      << "Start Frame : " << h.start_frame.value_or(0) << "\n"
      << "Image Width : " << h.width << "\n"
      << "Image Height : " << h.height << "\n"
      << "Color Type : " << h.color_type << "\n";
  if (h.color_type != "Mono") out << "Bayer Pattern : " << h.bayer << "\n";
  out << "Color Bit : " << h.color_bit << "\n"
      << "File Format : " << h.file_format << "\n"
      << "EffectiveBit Depth : " << (h.effective_bit ? h.effective_bit : h.color_bit) << "\n"
      << "EffectiveBit Side : " << (h.effective_high ? "Higher" : "Lower") << "\n"
      << "Comment Text : written by skjump synth\n\nEND\n";
  return out.str();
}

std::string CihxText(const CihHeader& h) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<cih>\n"
      << " <fileInfo><date>2026/01/01</date></fileInfo>\n"
      << " <recordInfo><recordRate>" << h.fps << "</recordRate></recordInfo>\n"
      << " <frameInfo><totalFrame>" << h.frames << "</totalFrame><recordedFrame>" << h.frames
      << "</recordedFrame><startFrame>" << h.start_frame.value_or(0) << "</startFrame></frameInfo>\n"
      << " <imageDataInfo>\n  <resolution><width>" << h.width << "</width><height>" << h.height << "</height></resolution>\n"
      << "  <colorInfo><type>" << h.color_type << "</type><bit>" << h.color_bit << "</bit>"
      << (h.color_type != "Mono" ? "<bayerPattern>" + h.bayer + "</bayerPattern>" : "") << "</colorInfo>\n"
      << "  <effectiveBit><depth>" << (h.effective_bit ? h.effective_bit : h.color_bit) << "</depth><side>"
      << (h.effective_high ? "Higher" : "Lower") << "</side></effectiveBit>\n </imageDataInfo>\n"
      << " <imageFileInfo><fileFormat>" << h.file_format << "</fileFormat></imageFileInfo>\n</cih>\n";
  return out.str();
}

}  // namespace skjump
