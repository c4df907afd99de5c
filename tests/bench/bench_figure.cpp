#include "tests/bench/bench_figure.h"

#include <cstdio>
#include <stdexcept>

#include "tests/bench/bench_timer.h"

namespace vsgrasp::bench {
namespace {

std::string format(double v, const std::string& unit) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), v >= 100 ? "%.0f %s" : v >= 10 ? "%.1f %s" : "%.3g %s", v, unit.c_str());
  return buf;
}

}  // namespace

std::optional<double> Figure::ratio() const {
  if (!floor || !(*floor > 0)) return std::nullopt;
  return value / *floor;
}

Figure make_figure(const FigureLabel& label, const std::vector<double>& values,
                   const std::vector<double>& floors) {
  Figure f;
  f.key = label.key;
  f.name = label.name;
  f.unit = label.unit;
  f.repetition = label.repetition;
  f.floor_note = label.floor_note;
  f.value = median(values);
  if (!floors.empty()) f.floor = median(floors);
  f.repetitions = static_cast<int>(values.size());
  return f;
}

const Figure& find_figure(const std::vector<Figure>& figures, const std::string& key) {
  for (const Figure& f : figures)
    if (f.key == key) return f;
  throw std::out_of_range("bench: no figure '" + key + "' measured");
}

void print_table(std::ostream& out, const std::vector<Figure>& figures) {
  char line[256];
  std::snprintf(line, sizeof(line), "%-40s %12s %12s %8s %4s\n", "figure", "time", "floor", "ratio", "N");
  out << line << std::string(80, '-') << "\n";
  for (const Figure& f : figures) {
    char ratio[16] = "-";
    if (const auto r = f.ratio()) std::snprintf(ratio, sizeof(ratio), "%.2fx", *r);
    std::snprintf(line, sizeof(line), "%-40s %12s %12s %8s %4d\n", f.name.c_str(),
                  format(f.value, f.unit).c_str(), f.floor ? format(*f.floor, f.unit).c_str() : "no floor",
                  ratio, f.repetitions);
    out << line;
  }
  out << "\nN = repetitions; each figure is the median of its N repetitions.\n";
  for (const Figure& f : figures)
    out << "  " << f.key << ": one repetition = " << f.repetition << "; " << f.floor_note << "\n";
}

nlohmann::ordered_json figures_json(const std::vector<Figure>& figures) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Figure& f : figures) {
    nlohmann::ordered_json e;
    e["name"] = f.name;
    e["unit"] = f.unit;
    e["value"] = f.value;
    e["floor"] = f.floor ? nlohmann::ordered_json(*f.floor) : nlohmann::ordered_json(nullptr);
    const auto r = f.ratio();
    e["ratio"] = r ? nlohmann::ordered_json(*r) : nlohmann::ordered_json(nullptr);
    e["repetitions"] = f.repetitions;
    e["repetition"] = f.repetition;
    e["floor_note"] = f.floor_note;
    for (const auto& [k, v] : f.extra.items()) e[k] = v;
    j[f.key] = e;
  }
  return j;
}

}  // namespace vsgrasp::bench
