#include "runs/scenario/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "runs/scenario/yaml_documents.h"

namespace vsgrasp::runs {
std::string range_text(double lo, double hi) {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "]";
  return s.str();
}

namespace {

std::string describe(const YAML::Node& value) {
  if (value.IsScalar()) return "'" + value.Scalar() + "'";
  if (value.IsSequence()) return "a list";
  if (value.IsMap()) return "a mapping";
  return "nothing";
}

// a digit 1-9 before the exponent: the text names a number other than zero
bool nonzero_mantissa(const std::string& text) {
  for (const char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c >= '1' && c <= '9') return true;
  }
  return false;
}

}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string key_path, std::shared_ptr<const std::string> file,
                 std::shared_ptr<ResolvedTree> resolved)
    : node_(std::move(node)),
      key_path_(std::move(key_path)),
      file_(std::move(file)),
      resolved_(std::move(resolved)) {
  // yaml-cpp keeps both entries of a duplicated key and lookups see the first: refuse it
  if (!node_.IsMap()) return;
  std::map<std::string, int> line_of;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const int line = kv.first.Mark().line + 1;
    const auto [it, fresh] = line_of.emplace(key, line);
    if (!fresh) {
      std::ostringstream m;
      m << *file_ << ":" << line << ": key '" << full_key(key) << "' appears twice (lines " << it->second
        << " and " << line << "): keep one";
      throw ScenarioError(m.str());
    }
  }
}

YamlMap YamlMap::load_file(const std::string& path) { return from_root(parse_file(path), path); }

YamlMap YamlMap::from_root(YAML::Node root, const std::string& label) {
  if (!root.IsMap()) {
    throw ScenarioError(label + ": a scenario must be a YAML mapping of sections (cube:, motion:, ...)");
  }
  return YamlMap(root, "", std::make_shared<const std::string>(label),
                 std::make_shared<ResolvedTree>(ResolvedTree::object()));
}

YAML::Node YamlMap::parse_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ScenarioError(path +
                        ": scenario file not found (give an existing .yaml file, e.g. "
                        "assets/scenarios/paper.yaml)");
  }
  YAML::Node root;
  try {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw ScenarioError(path + ": cannot read the scenario file");
    const std::vector<YAML::Node> docs = load_yaml_documents(text.str());
    if (docs.size() > 1)
      throw ScenarioError(path + ": holds " + std::to_string(docs.size()) +
                          " YAML documents (separated by '---'); a scenario file is one mapping");
    if (!docs.empty()) root = docs.front();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) return YAML::Node(YAML::NodeType::Map);  // empty: all defaults
  if (!root.IsMap()) {
    throw ScenarioError(path + ": a scenario file must be a YAML mapping of sections (cube:, motion:, ...)");
  }
  return root;
}

ResolvedTree& YamlMap::resolved_section() {
  ResolvedTree* at = resolved_.get();
  std::size_t begin = 0;
  while (!key_path_.empty() && begin <= key_path_.size()) {
    const std::size_t dot = std::min(key_path_.find('.', begin), key_path_.size());
    at = &(*at)[key_path_.substr(begin, dot - begin)];
    begin = dot + 1;
  }
  return *at;
}

void YamlMap::record(const std::string& key, ResolvedTree value) {
  if (resolved_) resolved_section()[key] = std::move(value);
}

std::string YamlMap::full_key(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void YamlMap::fail(const std::string& key, const YAML::Node& at, const std::string& what) const {
  std::ostringstream s;
  s << *file_;
  if (at.IsDefined() && at.Mark().line >= 0) s << ":" << at.Mark().line + 1;
  s << ": key '" << full_key(key) << "': " << what;
  throw ScenarioError(s.str());
}

bool YamlMap::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::get(const std::string& key) {
  read_.insert(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

double YamlMap::parse_number(const std::string& key, const YAML::Node& value, double lo, double hi) const {
  if (!value.IsScalar())
    fail(key, value, "expected a number in " + range_text(lo, hi) + ", got " + describe(value));
  double x = 0;
  try {
    x = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, value, "expected a number in " + range_text(lo, hi) + ", got " + describe(value));
  }
  if (!std::isfinite(x))
    fail(key, value, "expected a finite number in " + range_text(lo, hi) + ", got " + describe(value));
  if (x == 0 && nonzero_mantissa(value.Scalar()))  // yaml-cpp reads 1e-400 as 0
    fail(key, value,
         "'" + value.Scalar() +
             "' is nearer 0 than the smallest double and would read as 0; give 0 or a number in " +
             range_text(lo, hi));
  if (x == 0) x = 0.0;  // -0 reads as 0
  if (x < lo || x > hi)
    fail(key, value, "out of range: allowed " + range_text(lo, hi) + ", got " + describe(value));
  return x;
}

double YamlMap::number(const std::string& key, double fallback, double lo, double hi) {
  const YAML::Node value = get(key);
  const double x = !value.IsDefined() || value.IsNull() ? fallback : parse_number(key, value, lo, hi);
  record(key, x);
  return x;
}

int YamlMap::integer(const std::string& key, int fallback, int lo, int hi) {
  const YAML::Node value = get(key);
  int n = fallback;
  if (value.IsDefined() && !value.IsNull()) {
    const double x = parse_number(key, value, lo, hi);
    if (x != std::floor(x))
      fail(key, value, "expected a whole number in " + range_text(lo, hi) + ", got " + describe(value));
    n = static_cast<int>(x);
  }
  record(key, n);
  return n;
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  const YAML::Node value = get(key);
  bool b = fallback;
  if (value.IsDefined() && !value.IsNull()) {
    if (!value.IsScalar() || !YAML::convert<bool>::decode(value, b))
      fail(key, value, "expected true or false, got " + describe(value));
  }
  record(key, b);
  return b;
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) {
  const YAML::Node value = get(key);
  std::string t = fallback;
  if (value.IsDefined() && !value.IsNull()) {
    if (!value.IsScalar()) fail(key, value, "expected a text, got " + describe(value));
    t = value.Scalar();
  }
  record(key, t);
  return t;
}

std::string YamlMap::folder_name(const std::string& key, const std::string& fallback) {
  const YAML::Node value = get(key);
  const std::string t = text(key, fallback);
  const bool ok = !t.empty() && t.size() <= 100 && t != "." && t != ".." &&
                  t.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._+-") ==
                      std::string::npos;
  if (!ok)
    fail(key, value,
         "expected a name of 1 to 100 letters, digits and . _ + -, other than . and .. (it names the default "
         "output folder out/<name>), got '" +
             t + "'");
  return t;
}

std::string YamlMap::choice(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& allowed) {
  const YAML::Node value = get(key);
  if (!value.IsDefined() || value.IsNull()) {
    record(key, fallback);
    return fallback;
  }
  std::string allowed_text;
  for (const auto& a : allowed) allowed_text += (allowed_text.empty() ? "" : ", ") + a;
  if (!value.IsScalar()) fail(key, value, "expected one of {" + allowed_text + "}, got " + describe(value));
  for (const auto& a : allowed) {
    if (value.Scalar() != a) continue;
    record(key, a);
    return a;
  }
  fail(key, value, "expected one of {" + allowed_text + "}, got " + describe(value));
}

Interval YamlMap::interval(const std::string& key, Interval fallback, double lo, double hi) {
  const YAML::Node value = get(key);
  Interval out = fallback;
  if (value.IsDefined() && !value.IsNull()) {
    if (value.IsScalar()) {
      const double x = parse_number(key, value, lo, hi);
      out = {x, x};
    } else {
      if (!value.IsMap())
        fail(key, value, "expected a number or {min: a, max: b} within " + range_text(lo, hi));
      if (!value["min"].IsDefined() || !value["max"].IsDefined() || value["min"].IsNull() ||
          value["max"].IsNull())
        fail(key, value,
             "an interval needs both ends, {min: a, max: b} within " + range_text(lo, hi) +
                 " (or one number for a fixed value)");
      YamlMap sub(value, full_key(key), file_);
      out = {sub.number("min", fallback.min, lo, hi), sub.number("max", fallback.max, lo, hi)};
      sub.finish();
      if (out.min > out.max) fail(key, value, "min must not exceed max");
    }
  }
  record(key, {{"min", out.min}, {"max", out.max}});
  return out;
}

std::vector<double> YamlMap::numbers(const std::string& key, const std::vector<double>& fallback, double lo,
                                     double hi) {
  const YAML::Node value = get(key);
  std::vector<double> out = fallback;
  if (value.IsDefined() && !value.IsNull()) {
    const std::string expect =
        "expected a list of " + std::to_string(fallback.size()) + " numbers in " + range_text(lo, hi);
    if (!value.IsSequence() || value.size() != fallback.size())
      fail(key, value, expect + ", got " + describe(value));
    out.clear();
    for (const auto& item : value) out.push_back(parse_number(key, item, lo, hi));
  }
  record(key, out);
  return out;
}

std::vector<double> YamlMap::numbers_or_word(const std::string& key, const std::vector<double>& fallback,
                                             std::size_t size, const std::string& word, double lo,
                                             double hi) {
  const YAML::Node value = get(key);
  std::vector<double> out = fallback;
  if (value.IsDefined() && !value.IsNull()) {
    if (value.IsScalar() && value.Scalar() == word) {
      out.clear();
    } else {
      if (!value.IsSequence() || value.size() != size) {
        std::string expect = "expected '";
        expect += word;
        expect += "' or a list of " + std::to_string(size) + " numbers in " + range_text(lo, hi);
        fail(key, value, expect + ", got " + describe(value));
      }
      out.clear();
      for (const auto& item : value) out.push_back(parse_number(key, item, lo, hi));
    }
  }
  if (out.empty())
    record(key, word);
  else
    record(key, out);
  return out;
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node value = get(key);
  if (value.IsDefined() && !value.IsNull() && !value.IsMap()) {
    fail(key, value, "expected a mapping (a section of keys), got " + describe(value));
  }
  record(key, ResolvedTree::object());
  return YamlMap(value, full_key(key), file_, resolved_);
}

std::vector<std::string> YamlMap::texts(const std::string& key) {
  const YAML::Node value = get(key);
  std::vector<std::string> out;
  if (!value.IsDefined() || value.IsNull()) return out;
  if (!value.IsSequence()) fail(key, value, "expected a list of texts, got " + describe(value));
  for (const auto& item : value) {
    if (!item.IsScalar()) fail(key, item, "expected a list of texts, got " + describe(item) + " in it");
    out.push_back(item.Scalar());
  }
  record(key, out);
  return out;
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  const YAML::Node value = get(key);
  std::vector<YamlMap> out;
  if (!value.IsDefined() || value.IsNull()) return out;
  if (!value.IsSequence()) fail(key, value, "expected a list of mappings, got " + describe(value));
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string name = key + "[" + std::to_string(i) + "]";
    if (!value[i].IsMap()) fail(name, value[i], "expected a mapping, got " + describe(value[i]));
    out.emplace_back(value[i], full_key(name), file_, nullptr);
  }
  return out;
}

void YamlMap::refuse(const std::string& key, const std::string& what) const {
  const YAML::Node at = node_.IsMap() ? node_[key] : YAML::Node(YAML::NodeType::Undefined);
  fail(key, at.IsDefined() ? at : node_, what);
}

void YamlMap::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& item : node_) {
    if (!item.first.IsScalar())  // a YAML complex key ("? a: 1"): no scenario key is one
      fail(describe(item.first), item.first, "a key must be a plain name, not " + describe(item.first));
    const std::string key = item.first.Scalar();
    if (read_.count(key)) continue;
    std::string allowed;
    for (const auto& k : read_) allowed += (allowed.empty() ? "" : ", ") + k;
    fail(key, item.first, "unknown key (allowed here: " + allowed + ")");
  }
}

}  // namespace vsgrasp::runs
