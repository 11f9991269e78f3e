// report.html: the figures — each PNG named in a result's files read from the run folder and
// embedded as a base64 data URI, with the caption of its file stem.
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "core/safe_file.h"
#include "report/html_report.h"
#include "report/html_report_internal.h"

namespace tumbledock::report {

std::string Base64(const std::string& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += kAlphabet[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

namespace internal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// What a figure shows, from its file stem (report/gnuplot.cpp, report/campaign_output.cpp).
std::string Caption(const std::string& stem) {
  static const std::vector<std::pair<std::string, std::string>> kCaptions = {
      {"trajectory_3d", "Relative trajectory in the debris' LVLH frame O [m]: chaser centre of mass "
                        "r_CD and the docking-point offset r_pts (cf. paper Fig. 2)."},
      {"quaternion", "Relative attitude q_CD, vector part [-] (cf. paper Fig. 3)."},
      {"relative_rate", "Relative angular velocity w_CD in D [deg/s] (cf. paper Fig. 4)."},
      {"wheel_momentum", "Reaction-wheel momentum h_w in C and its norm [N·m·s], with H_max when "
                         "the study limits it (cf. paper Fig. 5)."},
      {"wheel_torque", "Wheel torque command τ_w in C [N·m]."},
      {"thrust", "Thrust F in C [N] (cf. paper Fig. 6)."},
      {"docking_position", "Docking-point offset r_pts in O [m] (cf. paper Fig. 7)."},
      {"docking_velocity", "Docking-point relative velocity v_pts in O [m/s] (cf. paper Fig. 8)."},
      {"peak_wheel_momentum_cases", "Peak wheel momentum |h_w| of each case [N·m·s] against the "
                                    "case's H_max (cf. paper Figs. 10, 11, 15, 16)."},
      {"feasible_plane", "Feasible (captured, not saturated) and infeasible cases in the plane "
                         "of the first two varied parameters."},
      {"sweep", "Peak wheel momentum along the sweep [N·m·s] (cf. paper Fig. 17)."},
  };
  for (const auto& [name, caption] : kCaptions) {
    if (stem == name) return caption;
  }
  if (stem.rfind("peak_vs_", 0) == 0) {
    return "Peak wheel momentum [N·m·s] of each case against " + stem.substr(8) + ".";
  }
  std::string words = stem;
  for (char& c : words) if (c == '_') c = ' ';
  return words + ".";
}

bool IsPng(const std::string& bytes) {
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

}  // namespace

std::string Figures(const json& files, const std::string& directory, const std::string& sub,
                    const std::string& title) {
  if (!files.is_object()) return "";
  std::string html;
  for (auto it = files.begin(); it != files.end(); ++it) {
    if (!it.value().is_string()) continue;
    const std::string name = it.value().get<std::string>();
    if (fs::path(name).extension() != ".png") continue;
    const std::string stem = fs::path(name).stem().string();
    const std::string shown = (fs::path(sub) / name).string();
    // report.json names its figures; `report DIR` may be run on a report.json from elsewhere, so
    // only a file inside DIR is read (core/safe_file.h): no absolute path, no "..", no link.
    std::string why;
    const std::optional<std::string> bytes = ReadFileInside(directory, shown, &why);
    if (!bytes) {
      html += "<p class=\"missing\">figure " + HtmlEscape(shown) +
              (why == kMissing ? std::string(" is missing") : " was left out: " + HtmlEscape(why)) +
              "</p>\n";
      continue;
    }
    if (!IsPng(*bytes)) {
      html += "<p class=\"missing\">figure " + HtmlEscape(shown) + " is not a PNG</p>\n";
      continue;
    }
    html += "<figure><img alt=\"" + HtmlEscape(title + ": " + stem) +
            "\" src=\"data:image/png;base64," + Base64(*bytes) + "\"><figcaption>" +
            HtmlEscape(shown + " — " + Caption(stem)) + "</figcaption></figure>\n";
  }
  return html;
}

}  // namespace internal
}  // namespace tumbledock::report
