// A sweep's report as pages for people: report.md and a self-contained report.html.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "engine/sweep/sweep_report.hpp"

namespace minav::engine {
namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v))
    return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string percent(double rate) {
  return fixed(100.0 * rate, 1) + " %";
}

std::string cm(double m) {
  return fixed(100.0 * m, 1);
}

double rate_of(const AxisGroup& g) {
  return g.tasks > 0 ? static_cast<double>(g.passed) / g.tasks : 0.0;
}

std::string headline(const SweepSummary& s) {
  std::ostringstream out;
  out << s.rows.size() << " tasks: " << s.passed << " passed, " << s.failed << " failed";
  if (s.crashed > 0)
    out << ", " << s.crashed << " crashed";
  if (s.timeout > 0)
    out << ", " << s.timeout << " timed out";
  if (s.error > 0)
    out << ", " << s.error << " refused";
  if (s.pending > 0)
    out << ", " << s.pending << " without a result";
  return out.str();
}

std::string verdict(const SweepSummary& s) {
  std::string rule = s.manifest.min_success_rate ? "The sweep's rule (success rate at least " +
                                                       percent(*s.manifest.min_success_rate) + ")"
                                                 : "The sweep's rule (every task passes)";
  return rule + (s.pass_holds ? " holds" : " fails");
}

// The failures of the sweep grouped by end reason, in order of first appearance.
std::vector<std::pair<std::string, std::vector<const SummaryRow*>>> failures_by_reason(
    const SweepSummary& s) {
  std::vector<std::pair<std::string, std::vector<const SummaryRow*>>> groups;
  for (const SummaryRow& r : s.rows) {
    if (r.passed)
      continue;
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& g) { return g.first == r.end_reason; });
    if (it == groups.end()) {
      groups.push_back({r.end_reason, {}});
      it = groups.end() - 1;
    }
    it->second.push_back(&r);
  }
  return groups;
}

// Why a task failed, in one line: the run's first failure, or the last line of its stderr.
std::string why_failed(const SummaryRow& r) {
  if (!r.failures.empty())
    return r.failures.front();
  std::string tail = r.result.stderr_tail;
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == ' '))
    tail.pop_back();
  const auto nl = tail.rfind('\n');
  std::string last = nl == std::string::npos ? tail : tail.substr(nl + 1);
  if (r.result.signal != 0)
    last = "signal " + std::to_string(r.result.signal) + (last.empty() ? "" : "; " + last);
  return last.empty() ? std::string("no result") : last;
}

std::string md_cell(std::string text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A cell's background for a success rate: red at 0, yellow at 0.5, green at 1.
std::string rate_colour(double rate) {
  char text[48];
  std::snprintf(text, sizeof text, "hsl(%d, 70%%, 80%%)",
                static_cast<int>(std::lround(rate * 120.0)));
  return text;
}

// The task's values on the grid's axes (the overrides that tell it from the others).
std::string overrides_text(const SweepSummary& s, const SummaryRow& r) {
  std::string text;
  for (const std::string& axis : s.manifest.axes)
    text += (text.empty() ? "" : ", ") + axis + "=" + axis_value(r, axis);
  return text;
}

// The overrides every task has (the sweep's `set`).
std::string set_text(const SweepSummary& s) {
  std::string text;
  if (s.rows.empty())
    return text;
  for (const std::string& path : s.manifest.set_paths)
    text += (text.empty() ? "" : ", ") + path + "=" + axis_value(s.rows.front(), path);
  return text;
}

// The distribution of max drift over the runs that have metrics, as an inline SVG histogram of
// 1 cm bins.
std::string drift_histogram_svg(const SweepSummary& s) {
  std::vector<double> drifts_cm;
  for (const SummaryRow& r : s.rows) {
    if (r.have_metrics && std::isfinite(r.drift_max_m))
      drifts_cm.push_back(100.0 * r.drift_max_m);
  }
  if (drifts_cm.empty())
    return "<p>No run has metrics yet.</p>\n";
  const double top =
      std::max(1.0, std::ceil(*std::max_element(drifts_cm.begin(), drifts_cm.end())));
  const int bins = static_cast<int>(std::min(60.0, top));
  const double width_cm = top / bins;
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (const double d : drifts_cm)
    ++counts[static_cast<std::size_t>(std::min(bins - 1, static_cast<int>(d / width_cm)))];
  const int highest = *std::max_element(counts.begin(), counts.end());
  const int w = 640, h = 220, left = 40, bottom = 30, top_margin = 10;
  const double bar_w = static_cast<double>(w - left - 10) / bins;
  std::ostringstream out;
  out << "<svg id=\"drift-histogram\" width=\"" << w << "\" height=\"" << h << "\" viewBox=\"0 0 "
      << w << " " << h << "\" role=\"img\" aria-label=\"max drift "
      << "distribution\">\n";
  const int plot_h = h - bottom - top_margin;
  for (int b = 0; b < bins; ++b) {
    const double bh =
        highest > 0 ? static_cast<double>(plot_h) * counts[static_cast<std::size_t>(b)] / highest
                    : 0.0;
    out << "<rect x=\"" << fixed(left + b * bar_w, 1) << "\" y=\""
        << fixed(top_margin + plot_h - bh, 1) << "\" width=\"" << fixed(bar_w - 1.0, 1)
        << "\" height=\"" << fixed(bh, 1) << "\" fill=\"#4a7ab5\"><title>" << fixed(b * width_cm, 1)
        << "–" << fixed((b + 1) * width_cm, 1) << " cm: " << counts[static_cast<std::size_t>(b)]
        << " runs</title></rect>\n";
  }
  out << "<line x1=\"" << left << "\" y1=\"" << h - bottom << "\" x2=\"" << w - 10 << "\" y2=\""
      << h - bottom << "\" stroke=\"#333\"/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double x = left + t * (w - left - 10) / 4.0;
    out << "<text x=\"" << fixed(x, 1) << "\" y=\"" << h - bottom + 16
        << "\" font-size=\"11\" text-anchor=\"middle\">" << fixed(t * top / 4.0, 1) << "</text>\n";
  }
  out << "<text x=\"" << w / 2 << "\" y=\"" << h - 2
      << "\" font-size=\"11\" text-anchor=\"middle\">max |lateral drift| (cm)</text>\n";
  out << "<text x=\"4\" y=\"" << top_margin + 10 << "\" font-size=\"11\">" << highest
      << "</text>\n</svg>\n";
  return out.str();
}

}  // namespace

std::string report_markdown(const SweepSummary& s) {
  std::ostringstream out;
  out << "# Sweep `" << s.manifest.name << "`\n\n";
  if (!s.manifest.description.empty())
    out << s.manifest.description << "\n\n";
  out << headline(s) << ".\n\n";
  out << "Success rate **" << percent(s.success_rate) << "** (95 % Wilson interval "
      << percent(s.interval.low) << " to " << percent(s.interval.high) << "). " << verdict(s)
      << ".\n";
  if (const std::string common = set_text(s); !common.empty())
    out << "\nEvery task: " << common << ".\n";
  for (const std::string& axis : report_axes(s)) {
    out << "\n## By " << axis << "\n\n| " << md_cell(axis)
        << " | tasks | passed | success rate | median max drift (cm) "
           "|\n|---|---:|---:|---:|---:|\n";
    for (const AxisGroup& g : axis_groups(s, axis)) {
      out << "| " << md_cell(g.value) << " | " << g.tasks << " | " << g.passed << " | "
          << percent(rate_of(g)) << " | " << cm(g.median_max_m) << " |\n";
    }
  }
  const auto failures = failures_by_reason(s);
  out << "\n## Failures\n\n";
  if (failures.empty())
    out << "None.\n";
  for (const auto& [reason, rows] : failures) {
    out << "- **" << reason << "** (" << rows.size() << "):\n";
    for (const SummaryRow* r : rows)
      out << "  - `" << r->task.id << "`: " << md_cell(why_failed(*r)) << "\n";
  }
  out << "\n## Tasks\n\n| task | status | end | max (cm) | rms (cm) | final (cm) | key images | "
         "wall (s) |\n|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const SummaryRow& r : s.rows) {
    out << "| [" << r.task.id << "](runs/" << r.task.id << "/) | " << to_string(r.result.status)
        << " | " << md_cell(r.end_reason) << " | " << (r.have_metrics ? cm(r.drift_max_m) : "–")
        << " | " << (r.have_metrics ? cm(r.drift_rms_m) : "–") << " | "
        << (r.have_metrics ? cm(r.drift_final_m) : "–") << " | "
        << (r.have_metrics ? std::to_string(r.key_images) : "–") << " | "
        << (r.result.status != TaskStatus::kPending ? fixed(r.result.wall_time_s, 1) : "–")
        << " |\n";
  }
  return out.str();
}

std::string report_html(const SweepSummary& s) {
  std::ostringstream out;
  const std::string name = html_escape(s.manifest.name);
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>minav "
         "sweep "
      << name << "</title>\n<style>\n"
      << "body{font-family:system-ui,sans-serif;margin:2em;color:#222;max-width:1200px}\n"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
         "th,td{border:1px solid #ccc;padding:3px 8px;text-align:right}\n"
         "th{background:#eee;cursor:pointer}\n"
         "td.t,th.t{text-align:left}\n"
         ".big{font-size:1.6em;font-weight:bold}\n"
         ".passed{color:#176b2c}.failed,.crashed,.timeout,.error,.pending{color:#a31515}\n"
         "section{margin-bottom:1.5em}\n"
      << "</style>\n</head>\n<body>\n";
  out << "<h1>Sweep <code>" << name << "</code></h1>\n";
  if (!s.manifest.description.empty())
    out << "<p>" << html_escape(s.manifest.description) << "</p>\n";
  out << "<section id=\"overall\"><p class=\"big\">Success rate " << percent(s.success_rate)
      << "</p>\n<p>95 % Wilson interval " << percent(s.interval.low) << " to "
      << percent(s.interval.high) << ". " << html_escape(headline(s)) << ". "
      << html_escape(verdict(s)) << ".</p>\n";
  if (const std::string common = set_text(s); !common.empty())
    out << "<p>Every task: <code>" << html_escape(common) << "</code>.</p>\n";
  out << "</section>\n";

  for (const std::string& axis : report_axes(s)) {
    out << "<section><h2>By " << html_escape(axis)
        << "</h2>\n<table class=\"axis\"><tr><th "
           "class=\"t\">"
        << html_escape(axis)
        << "</th><th>tasks</th><th>passed</th><th>success rate</th><th>median max drift "
           "(cm)</th></tr>\n";
    for (const AxisGroup& g : axis_groups(s, axis)) {
      out << "<tr><td class=\"t\">" << html_escape(g.value) << "</td><td>" << g.tasks << "</td><td>"
          << g.passed << "</td><td style=\"background:" << rate_colour(rate_of(g)) << "\">"
          << percent(rate_of(g)) << "</td><td>" << cm(g.median_max_m) << "</td></tr>\n";
    }
    out << "</table></section>\n";
  }

  const std::vector<std::string> axes = report_axes(s);
  if (axes.size() >= 2) {
    out << "<section><h2>Success rate by pairs of axes</h2>\n";
    for (std::size_t a = 0; a < axes.size(); ++a) {
      for (std::size_t b = a + 1; b < axes.size(); ++b) {
        const std::vector<AxisGroup> rows = axis_groups(s, axes[a]);
        const std::vector<AxisGroup> cols = axis_groups(s, axes[b]);
        const std::vector<AxisGroup> cells = pair_groups(s, axes[a], axes[b]);
        out << "<h3>" << html_escape(axes[a]) << " × " << html_escape(axes[b])
            << "</h3>\n<table class=\"heatmap\"><tr><th class=\"t\">" << html_escape(axes[a])
            << " \\ " << html_escape(axes[b]) << "</th>";
        for (const AxisGroup& c : cols)
          out << "<th>" << html_escape(c.value) << "</th>";
        out << "</tr>\n";
        for (std::size_t i = 0; i < rows.size(); ++i) {
          out << "<tr><td class=\"t\">" << html_escape(rows[i].value) << "</td>";
          for (std::size_t j = 0; j < cols.size(); ++j) {
            const AxisGroup& c = cells[i * cols.size() + j];
            if (c.tasks == 0) {
              out << "<td>–</td>";
              continue;
            }
            out << "<td style=\"background:" << rate_colour(rate_of(c)) << "\" title=\"" << c.passed
                << " of " << c.tasks << " passed; median max drift " << cm(c.median_max_m)
                << " cm\">" << percent(rate_of(c)) << "</td>";
          }
          out << "</tr>\n";
        }
        out << "</table>\n";
      }
    }
    out << "</section>\n";
  }

  out << "<section><h2>Max drift distribution</h2>\n" << drift_histogram_svg(s) << "</section>\n";

  out << "<section><h2>Failures</h2>\n";
  const auto failures = failures_by_reason(s);
  if (failures.empty())
    out << "<p>None.</p>\n";
  for (const auto& [reason, rows] : failures) {
    out << "<h3>" << html_escape(reason) << " (" << rows.size() << ")</h3>\n<ul>\n";
    for (const SummaryRow* r : rows) {
      out << "<li><a href=\"runs/" << html_escape(r->task.id) << "/\">" << html_escape(r->task.id)
          << "</a>: " << html_escape(why_failed(*r)) << "</li>\n";
    }
    out << "</ul>\n";
  }
  out << "</section>\n";

  out << "<section><h2>Tasks</h2>\n<p>Click a column's head to sort by it.</p>\n"
         "<table id=\"tasks\"><thead><tr><th class=\"t\">task</th><th class=\"t\">scenario</th>"
         "<th class=\"t\">grid values</th><th class=\"t\">status</th><th class=\"t\">end</th>"
         "<th>max (cm)</th><th>rms (cm)</th><th>final (cm)</th><th>key images</th>"
         "<th>collisions</th><th>lost frames</th><th>wall (s)</th><th>CPU (s)</th>"
         "<th class=\"t\">plot</th></tr></thead>\n<tbody>\n";
  for (const SummaryRow& r : s.rows) {
    const std::string id = html_escape(r.task.id);
    const char* status = to_string(r.result.status);
    const bool ran = r.result.status != TaskStatus::kPending;
    out << "<tr><td class=\"t\"><a href=\"runs/" << id << "/\">" << id
        << "</a></td><td class=\"t\">" << html_escape(r.task.scenario) << "</td><td class=\"t\">"
        << html_escape(overrides_text(s, r)) << "</td><td class=\"t " << status << "\">" << status
        << "</td><td class=\"t\">" << html_escape(r.end_reason) << "</td><td>"
        << (r.have_metrics ? cm(r.drift_max_m) : "–") << "</td><td>"
        << (r.have_metrics ? cm(r.drift_rms_m) : "–") << "</td><td>"
        << (r.have_metrics ? cm(r.drift_final_m) : "–") << "</td><td>"
        << (r.have_metrics ? std::to_string(r.key_images) : "–") << "</td><td>"
        << (r.have_metrics ? std::to_string(r.collisions) : "–") << "</td><td>"
        << (r.have_metrics ? std::to_string(r.lost_frames) : "–") << "</td><td>"
        << (ran ? fixed(r.result.wall_time_s, 1) : "–") << "</td><td>"
        << (ran ? fixed(r.result.cpu_time_s, 1) : "–") << "</td><td class=\"t\">";
    if (r.have_trajectory_plot)
      out << "<a href=\"runs/" << id << "/trajectory.png\">trajectory</a>";
    out << "</td></tr>\n";
  }
  out << "</tbody></table></section>\n";
  // Sorting by a column: numbers as numbers, "–" last.
  out << "<script>\n"
         "(function () {\n"
         "  var table = document.getElementById('tasks');\n"
         "  var heads = table.tHead.rows[0].cells;\n"
         "  function key(cell) {\n"
         "    var t = cell.textContent.trim();\n"
         "    var v = parseFloat(t);\n"
         "    return isNaN(v) || !/^-?[0-9.]/.test(t) ? t : v;\n"
         "  }\n"
         "  Array.prototype.forEach.call(heads, function (head, column) {\n"
         "    head.addEventListener('click', function () {\n"
         "      var body = table.tBodies[0];\n"
         "      var rows = Array.prototype.slice.call(body.rows);\n"
         "      var down = head.dataset.order !== 'up';\n"
         "      rows.sort(function (a, b) {\n"
         "        var x = key(a.cells[column]), y = key(b.cells[column]);\n"
         "        if (typeof x !== typeof y) return typeof x === 'number' ? -1 : 1;\n"
         "        return (x < y ? -1 : x > y ? 1 : 0) * (down ? 1 : -1);\n"
         "      });\n"
         "      rows.forEach(function (row) { body.appendChild(row); });\n"
         "      head.dataset.order = down ? 'up' : 'down';\n"
         "    });\n"
         "  });\n"
         "  document.body.setAttribute('data-ready', 'yes');\n"
         "})();\n"
         "</script>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace minav::engine
