#include "tests/golden/golden_table.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i) s += ',';
    s += f[i];
  }
  return s;
}

std::string field_after(const std::string& text, const std::string& key, const std::string& end) {
  const auto a = text.find(key);
  if (a == std::string::npos) return "";
  const auto b = text.find(end, a + key.size());
  return text.substr(a + key.size(), b == std::string::npos ? std::string::npos : b - a - key.size());
}

}  // namespace

const std::vector<GoldenColumn>& golden_columns() {
  // physics and commands: bit-deterministic on one build, 1e-6 covers compiler/libm differences;
  // pixel figures: 1e-4 px; phase and face status: exact
  static const std::vector<GoldenColumn> cols = [] {
    std::vector<GoldenColumn> c = {{"time_s", 1e-9}, {"phase", 0}};
    for (const char* n :
         {"q1_rad", "q2_rad", "q3_rad", "q4_rad", "q5_rad", "cmd1", "cmd2", "cmd3", "cmd4", "cmd5",
          "opening_m", "cube_x_m", "cube_y_m", "cube_z_m", "tcp_x_m", "tcp_y_m", "tcp_z_m"})
      c.push_back({n, 1e-6});
    c.push_back({"face_status", 0});
    for (const char* p : {"det", "pred", "ref"})
      for (int i = 0; i < 4; ++i)
        for (const char* a : {"_u", "_v"}) c.push_back({std::string(p) + a + std::to_string(i), 1e-4});
    c.push_back({"image_err_px", 1e-4});
    return c;
  }();
  return cols;
}

GoldenTable reduce_trajectory(const std::filesystem::path& trajectory, int every) {
  const auto lines = read_lines(trajectory);
  if (lines.empty()) throw std::runtime_error(trajectory.string() + " is empty");
  const auto header = split_csv(lines[0]);
  GoldenTable t;
  t.header = {"row"};
  std::vector<std::size_t> index;
  for (const auto& c : golden_columns()) {
    const auto it = std::find(header.begin(), header.end(), c.name);
    if (it == header.end()) throw std::runtime_error(trajectory.string() + " has no column " + c.name);
    index.push_back(static_cast<std::size_t>(it - header.begin()));
    t.header.push_back(c.name);
  }
  for (std::size_t r = 1; r < lines.size(); r += static_cast<std::size_t>(every)) {
    const auto f = split_csv(lines[r]);
    if (f.size() != header.size())
      throw std::runtime_error(trajectory.string() + ": short row " + std::to_string(r));
    std::vector<std::string> row = {std::to_string(r - 1)};
    for (std::size_t i : index) row.push_back(f[i]);
    t.rows.push_back(row);
  }
  return t;
}

void write_golden(const std::filesystem::path& path, const GoldenTable& t) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const auto& [k, v] : t.provenance) out << "# " << k << ": " << v << "\n";
  out << join(t.header) << "\n";
  for (const auto& r : t.rows) out << join(r) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

GoldenTable read_golden(const std::filesystem::path& path) {
  GoldenTable t;
  bool have_header = false;
  for (const auto& line : read_lines(path)) {
    if (line.rfind("# ", 0) == 0) {
      const auto colon = line.find(": ");
      if (colon != std::string::npos) t.provenance[line.substr(2, colon - 2)] = line.substr(colon + 2);
    } else if (!have_header) {
      t.header = split_csv(line);
      have_header = true;
    } else {
      t.rows.push_back(split_csv(line));
    }
  }
  if (!have_header) throw std::runtime_error(path.string() + " has no header line");
  return t;
}

GoldenDiff compare_golden(const GoldenTable& golden, const GoldenTable& now) {
  if (golden.header != now.header)
    throw std::runtime_error("the golden's columns (" + join(golden.header) + ") differ from this test's (" +
                             join(now.header) + ")");
  std::map<std::string, double> tol;
  for (const auto& c : golden_columns()) tol[c.name] = c.tolerance;
  GoldenDiff d;
  d.length_differs = golden.rows.size() != now.rows.size();
  const std::size_t n = std::min(golden.rows.size(), now.rows.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& want = golden.rows[i];
    const auto& got = now.rows[i];
    if (want.size() != golden.header.size() || got.size() != golden.header.size())
      throw std::runtime_error("malformed golden row " + std::to_string(i));
    for (std::size_t c = 0; c < golden.header.size(); ++c) {
      const std::string& name = golden.header[c];
      const double e = name == "row" ? 0.0 : tol[name];
      bool same = want[c] == got[c];
      if (!same && e > 0) {
        const double a = std::stod(want[c]), b = std::stod(got[c]);
        same = (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= e;
      }
      if (same) continue;
      if (d.diverged_values++ == 0) {
        std::ostringstream s;
        s << "column " << name << ", trajectory row " << got[0] << " (time_s " << got[1] << "): golden "
          << want[c] << ", now " << got[c]
          << (e > 0 ? " (tolerance " + std::to_string(e) + ")" : " (must match exactly)");
        d.first = s.str();
      }
    }
  }
  if (d.first.empty() && d.length_differs)
    d.first = "the episode now logs " + std::to_string(now.rows.size()) + " sampled rows, the golden " +
              std::to_string(golden.rows.size()) + " (it ends at another time)";
  return d;
}

std::string gl_renderer_from_log(const std::string& err) {
  return field_after(err, "GL_RENDERER=", ", GL_VERSION=");
}
std::string gl_version_from_log(const std::string& err) { return field_after(err, "GL_VERSION=", "\n"); }

}  // namespace vsgrasp::tests
