#include "plot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "rotation_options.hpp"
#include "rotkey/number_format.hpp"
#include "rotkey/playback.hpp"
#include "text.hpp"

namespace rotkey::cli {
namespace {

constexpr int kWidth = 960;
constexpr int kLeft = 70, kRight = 130;  // room for the value axis and the legend
constexpr int kCurveHeight = 170, kSpeedHeight = 70, kGap = 28, kTitle = 24;
constexpr int kPanelHeight = kTitle + kCurveHeight + kGap + kSpeedHeight + 40;
constexpr int kSamples = 600;
const char* const kColors[] = {"#d62728", "#2ca02c", "#1f77b4", "#9467bd"};

std::string xmlText(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) { return formatNumberRounded(std::round(v * 100) / 100); }

// Evenly spaced, readable tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo > 0 ? hi - lo : 1;
  const double raw = span / 4;
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push_back(std::fabs(v) < step * 1e-9 ? 0 : v);
  return out;
}

struct Axes {
  double t0, t1, lo, hi;
  int x, y, w, h;
  double px(double t) const { return x + (t - t0) / (t1 - t0 > 0 ? t1 - t0 : 1) * w; }
  double py(double v) const { return y + h - (v - lo) / (hi - lo > 0 ? hi - lo : 1) * h; }
};

void frame(std::string& svg, const Axes& a, const std::string& y_label) {
  svg += "<rect x=\"" + std::to_string(a.x) + "\" y=\"" + std::to_string(a.y) + "\" width=\"" + std::to_string(a.w) + "\" height=\"" +
         std::to_string(a.h) + "\" fill=\"#fafafa\" stroke=\"#888\"/>\n";
  for (double v : ticks(a.lo, a.hi)) {
    svg += "<line x1=\"" + std::to_string(a.x) + "\" x2=\"" + std::to_string(a.x + a.w) + "\" y1=\"" + number(a.py(v)) + "\" y2=\"" + number(a.py(v)) +
           "\" stroke=\"#e0e0e0\"/><text x=\"" + std::to_string(a.x - 6) + "\" y=\"" + number(a.py(v) + 4) + "\" text-anchor=\"end\">" + number(v) + "</text>\n";
  }
  for (double t : ticks(a.t0, a.t1)) {
    svg += "<line x1=\"" + number(a.px(t)) + "\" x2=\"" + number(a.px(t)) + "\" y1=\"" + std::to_string(a.y + a.h) + "\" y2=\"" +
           std::to_string(a.y + a.h + 4) + "\" stroke=\"#888\"/><text x=\"" + number(a.px(t)) + "\" y=\"" + std::to_string(a.y + a.h + 16) +
           "\" text-anchor=\"middle\">" + number(t) + "</text>\n";
  }
  svg += "<text x=\"14\" y=\"" + number(a.y + a.h / 2.0) + "\" transform=\"rotate(-90 14 " + number(a.y + a.h / 2.0) + ")\" text-anchor=\"middle\">" +
         y_label + "</text>\n";
}

std::string polyline(const std::vector<std::pair<double, double>>& points, const char* color) {
  std::string out = "<polyline fill=\"none\" stroke=\"" + std::string(color) + "\" stroke-width=\"1.6\" points=\"";
  for (const auto& [x, y] : points) out += number(x) + "," + number(y) + " ";
  return out + "\"/>\n";
}

// plot writes SVG: an output named for another format (curves.png) or a folder is refused.
Status svgOutputName(const std::string& path) {
  if (path == "-") return {};
  if (Status folder = io::refuseFolderOutput(path); !folder.ok()) return folder;
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!extension.empty() && extension != ".svg") return {Code::kUsage, "", path + ": plot writes SVG; name the output .svg"};
  return {};
}

}  // namespace

void setupPlot(CLI::App& app, PlotOptions& options) {
  CLI::App* plot = app.add_subcommand("plot",
                                      "Draw every rotation channel as an SVG: components over time with the keys marked, and the\n"
                                      "angular speed below.");
  setExamples(*plot, {"rotkey plot model.glb -o curves.svg --node Hips --rotation euler --order ZXY", "rotkey plot mocap.bvh -o hips.svg --node Hips"},
              std::string(kReadsFormats) + "; writes SVG.");
  plot->add_option("input", options.input, "Input file (.json, .gltf, .glb, .bvh, .fbx), or - for standard input")->required();
  plot->add_option("-o,--output", options.output, "Output .svg, or - for standard output")->required();
  plot->add_option("--from", options.from, "Input format when reading standard input");
  plot->add_option("--node", options.node, "Only channels of the node with this name");
  plot->add_option("--animation", options.animation, "Only channels of the animation with this name");
  plot->add_option("--rotation", options.rotation, "quaternion (default) or euler/fixed: continuous angles in degrees");
  plot->add_option("--order", options.order, "Axis order for --rotation euler/fixed");
  plot->add_option("--frame", options.frame, "intrinsic or extrinsic, with --rotation euler");
  plot->add_flag("--allow-outside-paths", options.allow_outside_paths, "Read buffers outside the input's folder");
}

// The panel of one channel, `top` pixels down: its components (or angles) over time with the
// keys marked, and its angular speed below.
std::string channelPanel(const Track& track, int top, const RotationFormat& format, const std::vector<std::string>& labels) {
  const bool euler = format.representation == Representation::kEuler;
  std::string svg;
  const RotationCurve played(track);
  CurveSampler curve(played);
  const double t0 = track.times.front(), t1 = track.times.back() > t0 ? track.times.back() : t0 + 1;
  // Samples plus the keys themselves, in time order, so corners are drawn where they are.
  std::vector<double> times;
  for (int s = 0; s <= kSamples; ++s) times.push_back(t0 + (t1 - t0) * s / kSamples);
  times.insert(times.end(), track.times.begin(), track.times.end());
  std::sort(times.begin(), times.end());
  const int width = parameterCount(format.representation);
  std::vector<std::vector<double>> values;
  std::vector<double> previous;
  for (double t : times) {
    std::vector<double> v(width);
    parametersFromQuat(format, curve.at(t), previous.empty() ? nullptr : previous.data(), v.data());
    previous = v;
    values.push_back(euler ? std::vector<double>{v[0] * 180 / kPi, v[1] * 180 / kPi, v[2] * 180 / kPi} : std::vector<double>{v[1], v[2], v[3], v[0]});
  }
  double lo = 1e300, hi = -1e300;
  for (const auto& v : values)
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  if (hi - lo < 1e-9) lo -= 1, hi += 1;
  const double pad = (hi - lo) * 0.05;
  const Axes curve_axes{t0, t1, lo - pad, hi + pad, kLeft, top + kTitle, kWidth - kLeft - kRight, kCurveHeight};
  svg += "<g class=\"channel\">\n<text x=\"" + std::to_string(kLeft) + "\" y=\"" + std::to_string(top + 14) + "\" font-size=\"13\" font-weight=\"bold\">" +
         xmlText(trackName(track)) + "</text>\n";
  frame(svg, curve_axes, euler ? "angle (deg)" : "component");
  for (int c = 0; c < static_cast<int>(labels.size()); ++c) {
    std::vector<std::pair<double, double>> points;
    for (size_t s = 0; s < times.size(); ++s) points.push_back({curve_axes.px(times[s]), curve_axes.py(values[s][c])});
    svg += polyline(points, kColors[c]);
    for (double kt : track.times) {
      const auto it = std::lower_bound(times.begin(), times.end(), kt);
      const double v = values[static_cast<size_t>(it - times.begin())][c];
      svg += "<circle class=\"key\" cx=\"" + number(curve_axes.px(kt)) + "\" cy=\"" + number(curve_axes.py(v)) + "\" r=\"2.6\" fill=\"" + kColors[c] + "\"/>\n";
    }
    const int ly = curve_axes.y + 14 + c * 16;
    svg += "<line x1=\"" + std::to_string(kWidth - kRight + 12) + "\" x2=\"" + std::to_string(kWidth - kRight + 32) + "\" y1=\"" + std::to_string(ly - 4) +
           "\" y2=\"" + std::to_string(ly - 4) + "\" stroke=\"" + kColors[c] + "\" stroke-width=\"2\"/><text x=\"" + std::to_string(kWidth - kRight + 38) +
           "\" y=\"" + std::to_string(ly) + "\">" + labels[c] + "</text>\n";
  }
  // Angular speed: the angle between neighbouring samples over their time step.
  std::vector<std::pair<double, double>> speed;
  double top_speed = 0;
  for (size_t s = 1; s < times.size(); ++s) {
    const double dt = times[s] - times[s - 1];
    if (dt <= 0) continue;
    const double w = angularDistance(curve.at(times[s - 1]), curve.at(times[s])) / dt * 180 / kPi;
    speed.push_back({0.5 * (times[s] + times[s - 1]), w});
    top_speed = std::max(top_speed, w);
  }
  const Axes speed_axes{t0, t1, 0, top_speed > 0 ? top_speed * 1.1 : 1, kLeft, curve_axes.y + kCurveHeight + kGap, curve_axes.w, kSpeedHeight};
  frame(svg, speed_axes, "deg/s");
  std::vector<std::pair<double, double>> points;
  for (const auto& [t, w] : speed) points.push_back({speed_axes.px(t), speed_axes.py(w)});
  svg += polyline(points, "#444");
  svg += "<text x=\"" + number(kLeft + curve_axes.w / 2.0) + "\" y=\"" + std::to_string(speed_axes.y + kSpeedHeight + 30) +
         "\" text-anchor=\"middle\">time (s)</text>\n</g>\n";
  return svg;
}

int runPlot(const PlotOptions& options, const CommonOptions& common) {
  Result<RotationChoice> choice = parseRotationOptions(options.rotation, options.order, options.frame, "deg");
  if (!choice.ok()) return reportError("", choice.status());
  const RotationFormat format = choice.value().format.value_or(RotationFormat{});
  const bool euler = format.representation == Representation::kEuler;
  if (format.representation != Representation::kQuaternion && !euler) {
    return reportError("", {Code::kUsage, "", "plot draws quaternions or Euler/fixed angles"});
  }
  if (Status named = svgOutputName(options.output); !named.ok()) return reportError("", named);
  Status spared = io::checkStandardOutputIsNotAnInput({options.input}, {options.output});
  if (!spared.ok()) return reportError("", spared);
  const std::string name = displayName(options.input);
  Result<LoadedInput> loaded = loadInput(options.input, {options.from, options.allow_outside_paths, std::nullopt, false});
  if (!loaded.ok()) return reportError(loaded.status().code == Code::kUsage ? "" : name, loaded.status());
  for (const std::string& warning : loaded.value().warnings) reportWarning(common, name, warning);
  std::vector<io::NamedPath> reads, writes;
  addReads(reads, options.input, loaded.value(), "the input");
  addWrites(writes, options.output, io::Format::kJson, false, "-o", nullptr);
  if (Status aliased = io::checkNothingWrittenIsRead(reads, writes); !aliased.ok()) return reportError("", aliased);

  std::vector<const Track*> tracks;
  for (const Track& t : loaded.value().clip.tracks) {
    if (t.path != Path::kRotation) continue;
    if (!options.node.empty() && t.target != options.node) continue;
    if (!options.animation.empty() && t.animation != options.animation) continue;
    tracks.push_back(&t);
  }
  if (tracks.empty()) return reportError(name, invalidInput("", "no rotation channel to plot"));

  const int height = static_cast<int>(tracks.size()) * kPanelHeight + 10;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(kWidth) + "\" height=\"" + std::to_string(height) +
                    "\" viewBox=\"0 0 " + std::to_string(kWidth) + " " + std::to_string(height) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::vector<std::string> labels = euler ? std::vector<std::string>{std::string(1, "XYZ"[format.euler.sequence.axes[0]]) + " (1st)",
                                                                          std::string(1, "XYZ"[format.euler.sequence.axes[1]]) + " (2nd)",
                                                                          std::string(1, "XYZ"[format.euler.sequence.axes[2]]) + " (3rd)"}
                                                : std::vector<std::string>{"x", "y", "z", "w"};
  for (size_t p = 0; p < tracks.size(); ++p) svg += channelPanel(*tracks[p], static_cast<int>(p) * kPanelHeight + 10, format, labels);
  svg += "</svg>\n";
  Status written = io::writeOutputs({{options.output, svg}});
  if (!written.ok()) return reportError("", written);
  return 0;
}

}  // namespace rotkey::cli
