#include "report.hpp"

#include "rotkey/number_format.hpp"

namespace rotkey::cli {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(c));
      out += escape;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string degrees(double radians) { return formatNumberRounded(radians * 180.0 / kPi); }

// A bound printed so that rounding to the printed digits never takes it below the truth.
std::string roundedUp(double value) { return formatNumberRounded(value * (1 + 1e-12)); }

}  // namespace

std::string reportJson(const std::vector<ChannelReport>& channels, std::optional<double> max_world_error) {
  std::string out = "{\"channels\": [";
  for (size_t n = 0; n < channels.size(); ++n) {
    const Track& t = *channels[n].track;
    const ResampleReport& r = channels[n].report;
    out += n > 0 ? ",\n  " : "\n  ";
    out += "{\"target\": " + (t.target.empty() ? std::to_string(t.node) : quoted(t.target));
    if (t.node >= 0) out += ", \"node\": " + std::to_string(t.node);
    out += ", \"animation\": " + quoted(t.animation);
    out += std::string(", \"path\": \"") + pathName(t.path) + "\"";
    out += ", \"keys_in\": " + std::to_string(r.keys_in) + ", \"keys_out\": " + std::to_string(r.keys_out);
    if (t.path == Path::kRotation) {
      out += ", \"max_error_deg\": " + degrees(r.max_error_rad) + ", \"rms_error_deg\": " + degrees(r.rms_error_rad);
    } else {
      out += ", \"max_distance\": " + formatNumberRounded(r.max_distance) + ", \"rms_distance\": " + formatNumberRounded(r.rms_distance);
    }
    if (channels[n].max_world_error) out += ", \"max_world_error\": " + roundedUp(*channels[n].max_world_error);
    out += ", \"sign_flips_fixed\": " + std::to_string(r.sign_flips_fixed);
    out += ", \"segments_split\": " + std::to_string(r.segments_split);
    out += ", \"warnings\": [";
    for (size_t w = 0; w < r.warnings.size(); ++w) out += (w > 0 ? ", " : "") + quoted(r.warnings[w]);
    out += "]}";
  }
  out += channels.empty() ? "]" : "\n]";
  if (max_world_error) out += ", \"max_world_error\": " + roundedUp(*max_world_error);
  out += "}\n";
  return out;
}

}  // namespace rotkey::cli
