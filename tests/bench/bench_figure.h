// One benchmark figure (a median of N repetitions, its floor and the ratio) and the two ways bench_all
// reports them: a table on stdout and bench.json.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace vsgrasp::bench {

struct Figure {
  std::string key;              // bench.json key, e.g. "render_640x480"
  std::string name;             // table row
  std::string unit;             // "us", "ms", or "x" (a real-time factor, higher is better)
  double value = 0;             // median of the repetitions
  std::optional<double> floor;  // the floor, same unit; empty: no fair floor (floor_note says why)
  std::string floor_note;       // what the floor is, or "no floor: ..."
  int repetitions = 0;          // N
  std::string repetition;       // what one repetition is, e.g. "50 frames"
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();  // further facts (counts, parts)

  /// value / floor, when there is a floor.
  std::optional<double> ratio() const;
};

/// What a figure is, apart from its numbers.
struct FigureLabel {
  std::string key, name, unit;  // as in Figure
  std::string repetition;       // what one repetition is
  std::string floor_note;       // what the floor is, or "no floor: ..."
};

/// value = median(values), floor = median(floors) (none when `floors` is empty), N = values.size().
Figure make_figure(const FigureLabel& label, const std::vector<double>& values,
                   const std::vector<double>& floors = {});

/// The figure with `key`; throws std::out_of_range naming it when there is none.
const Figure& find_figure(const std::vector<Figure>& figures, const std::string& key);

/// Table: name, time, floor, ratio, N; then what each floor is.
void print_table(std::ostream& out, const std::vector<Figure>& figures);

/// {key: {name, unit, value, floor, ratio, repetitions, repetition, floor_note, ...extra}} in order.
nlohmann::ordered_json figures_json(const std::vector<Figure>& figures);

}  // namespace vsgrasp::bench
