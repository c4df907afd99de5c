#include "runs/scenario/yaml_documents.h"

#include <yaml-cpp/eventhandler.h>

#include <optional>
#include <sstream>

namespace vsgrasp::runs {
namespace {

/// Where each document's first node starts.
class FirstMarks : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> first;
  void OnDocumentStart(const YAML::Mark&) override { first.reset(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { at(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { at(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override {
    at(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    at(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    at(m);
  }
  void OnMapEnd() override {}

 private:
  void at(const YAML::Mark& m) {
    if (!first) first = m;
  }
};

}  // namespace

std::vector<YAML::Node> load_yaml_documents(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  FirstMarks marks;
  std::optional<int> previous;  // the first node's position in the previous document
  while (parser.HandleNextDocument(marks)) {
    const int pos = marks.first ? marks.first->pos : -1;
    if (previous && pos == *previous)
      throw YAML::ParserException(*marks.first,
                                  "the text cannot be read past this point (a ',' or ':' out "
                                  "of place?)");
    previous = pos;
  }
  return YAML::LoadAll(text);
}

}  // namespace vsgrasp::runs
