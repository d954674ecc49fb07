#include <algorithm>
#include <atomic>
#include <stdexcept>

#include <anchorlab/common/error.hpp>
#include <anchorlab/reasoning/ddc_filter.hpp>
#include <anchorlab/reasoning/prolog_engine.hpp>

namespace anchorlab::reasoning {
namespace {

// A Prolog atom for `text`, quoted.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out + "'";
}

std::string valueOf(const Bindings& row, const std::string& name) {
  for (const auto& [variable, value] : row) {
    if (variable == name) {
      return value;
    }
  }
  throw std::runtime_error("DDC filter: no binding for " + name);
}

}  // namespace

DdcFilter::DdcFilter(const std::string& model_path, Params params) : params_(params) {
  if (params_.particles == 0) {
    throw InputError("DDC filter: the particle count must be at least 1");
  }
  static std::atomic<int> next_model{0};
  model_ = "ddc_model_" + std::to_string(next_model++);
  PrologEngine& prolog = PrologEngine::instance();
  const std::vector<Bindings> rows =
      prolog.solutions("ddc_model:ddc_load_model(" + quoted(model_path) + ", " + model_ +
                       ", P), atomic_list_concat(P, '; ', Text)");
  const std::string problems = rows.empty() ? "" : valueOf(rows.front(), "Text");
  // Text comes back quoted; an empty list joins to ''.
  if (problems != "''") {
    throw InputError(problems.size() >= 2 ? problems.substr(1, problems.size() - 2) : problems);
  }
  prolog.solutions("ddc_filter:ddc_init(" + model_ + ", " + std::to_string(params_.particles) +
                   ", " + std::to_string(params_.seed) + ")");
}

DdcFilter::~DdcFilter() {
  try {
    PrologEngine::instance().solutions("ddc_filter:ddc_free(" + model_ + ")");
  } catch (const std::exception&) {
    // Nothing to be done about a failure to free while being destroyed.
  }
}

void DdcFilter::step(const std::vector<std::string>& evidence) {
  std::string list = "[";
  for (const std::string& item : evidence) {
    list += (list.size() > 1 ? ", " : "") + item;
  }
  list += "]";
  const std::vector<Bindings> rows = PrologEngine::instance().solutions(
      "ddc_filter:ddc_step(" + model_ + ", " + list + ", [resample_below(" +
      std::to_string(params_.resample_below) + "), threads(" +
      std::to_string(std::max<std::size_t>(1, params_.threads)) + "), max_groups(" +
      std::to_string(params_.max_distinct) + ")])");
  if (rows.empty()) {
    // A step that fails (rather than raises) would leave the belief where it was unseen.
    throw std::runtime_error("DDC filter: the step failed (a model goal failed where it must not)");
  }
  ++steps_;
}

std::string DdcFilter::atom(const std::string& text) {
  return quoted(text);
}

std::vector<QueryAnswer> DdcFilter::query(const std::string& goal) const {
  // The answer list is named _A so that it is not written out as text with every answer.
  return answersOf("ddc_filter:ddc_query(" + model_ + ", (" + goal +
                   "), _A), member(_G-P, _A), term_string(_G, Instance)");
}

std::vector<QueryAnswer> DdcFilter::relations(const std::string& subject) const {
  return answersOf("ddc_filter:ddc_relations(" + model_ + ", " + quoted(subject) +
                   ", _A), member(_G-P, _A), term_string(_G, Instance)");
}

ParticleTable DdcFilter::particleValues(const std::vector<std::string>& variables,
                                        std::size_t arity) const {
  std::string list = "[";
  for (const std::string& variable : variables) {
    list += (list.size() > 1 ? ", " : "") + variable;
  }
  list += "]";
  const std::vector<double> flat =
      PrologEngine::instance().numbers("ddc_filter:ddc_particle_numbers(" + model_ + ", " + list +
                                           ", " + std::to_string(arity) + ", Flat)",
                                       "Flat");
  ParticleTable table;
  table.variables = variables.size();
  table.arity = arity;
  const std::size_t stride = 1 + variables.size() * arity;
  if (flat.size() % stride != 0) {
    throw std::runtime_error("DDC filter: particle values of unexpected size");
  }
  table.weights.reserve(flat.size() / stride);
  table.values.reserve(flat.size() / stride * (stride - 1));
  for (std::size_t start = 0; start < flat.size(); start += stride) {
    table.weights.push_back(flat[start]);
    table.values.insert(table.values.end(), flat.begin() + static_cast<long>(start) + 1,
                        flat.begin() + static_cast<long>(start + stride));
  }
  return table;
}

std::vector<QueryAnswer> DdcFilter::answersOf(const std::string& goal) const {
  const std::vector<Bindings> rows = PrologEngine::instance().solutions(goal, 100000);
  std::vector<QueryAnswer> answers;
  for (const Bindings& row : rows) {
    std::string instance = valueOf(row, "Instance");
    if (instance.size() >= 2 && instance.front() == '"') {
      instance = instance.substr(1, instance.size() - 2);
    }
    answers.push_back({instance, std::stod(valueOf(row, "P"))});
  }
  std::stable_sort(answers.begin(), answers.end(),
                   [](const auto& a, const auto& b) { return a.probability > b.probability; });
  return answers;
}

std::size_t DdcFilter::distinctParticles() const {
  const std::vector<Bindings> rows =
      PrologEngine::instance().solutions("ddc_filter:ddc_groups(" + model_ + ", G)");
  return static_cast<std::size_t>(std::stoul(valueOf(rows.at(0), "G")));
}

double DdcFilter::effectiveSampleSize() const {
  const std::vector<Bindings> rows =
      PrologEngine::instance().solutions("ddc_filter:ddc_ess(" + model_ + ", E)");
  return std::stod(valueOf(rows.at(0), "E"));
}

}  // namespace anchorlab::reasoning
