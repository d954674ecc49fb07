#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace anchorlab::reasoning {

/// One answer of a query: an instance of the goal (Prolog text) and the probability mass of
/// the particles where it holds.
struct QueryAnswer {
  std::string instance;
  double probability = 0.0;
};

/// Every particle's weight and the values of some random variables in it, each of the same
/// number of components (a position: 3).
struct ParticleTable {
  std::size_t variables = 0;
  std::size_t arity = 0;
  /// Normalised weight of each particle.
  std::vector<double> weights;
  /// Particle-major: component c of variable v in particle p at (p * variables + v) * arity + c;
  /// NaN where the particle does not define the variable.
  std::vector<double> values;

  std::size_t particles() const { return weights.size(); }
  double value(std::size_t particle, std::size_t variable, std::size_t component) const {
    return values[(particle * variables + variable) * arity + component];
  }
};

/// A DDC particle filter over one model file, run by the embedded SWI-Prolog
/// (reasoning/ddc_filter.pl). Not thread-safe per instance; instances share the one Prolog
/// runtime, each under a model name of its own.
class DdcFilter {
 public:
  struct Params {
    /// Particles of the filter.
    std::size_t particles = 1000;
    /// Seeds the sampling; the same seed, model and evidence give the same beliefs.
    std::uint64_t seed = 1;
    /// Resample (systematically) when the effective sample size falls under this fraction of
    /// the particle count.
    double resample_below = 0.5;
    /// Threads that step the particles (blocks of distinct particles, each on a Prolog thread
    /// of its own). The beliefs are the same for every thread count.
    std::size_t threads = 1;
    /// Distinct particles kept after a step: past this, the particles are resampled to this
    /// many systematic draws (every hypothesis of weight 1 / max_distinct or more is kept).
    /// A distinct particle whose step draws a random number is stepped in about
    /// max_distinct × its share of the particles copies, not once per particle. A step costs
    /// one call of the model per distinct particle and per copy, so this bounds it. 0: no
    /// bound.
    std::size_t max_distinct = 0;
  };

  /// Loads the model at `model_path`. Throws InputError naming every problem with its file
  /// and line (a syntax error, an unknown distribution, a missing file).
  DdcFilter(const std::string& model_path, Params params);
  /// Frees the particles and the model's clauses in Prolog.
  ~DdcFilter();
  DdcFilter(const DdcFilter&) = delete;
  DdcFilter& operator=(const DdcFilter&) = delete;

  /// One time step with `evidence`, each `observation(Term) ~= Value` as Prolog text. Throws
  /// std::runtime_error with the model's error when a clause raises one.
  void step(const std::vector<std::string>& evidence);

  /// Every instance of `goal` (e.g. "under(block, C)" or "pos(cup) ~= P") true in the current
  /// belief, with its probability, most probable first.
  std::vector<QueryAnswer> query(const std::string& goal) const;

  /// The current values of `variables` (random-variable terms as Prolog text, e.g.
  /// "pos('cup-2')"), each a number or a list of `arity` numbers, in every particle.
  ParticleTable particleValues(const std::vector<std::string>& variables, std::size_t arity) const;

  /// Every binary fact about `subject` (an atom, e.g. "block-3") true in some particle —
  /// under('block-3', 'cup-2'), occluded_by(...), whatever relation the model defines — with
  /// its probability, most probable first.
  std::vector<QueryAnswer> relations(const std::string& subject) const;

  /// Quotes `text` as a Prolog atom ('cup-2').
  static std::string atom(const std::string& text);

  /// 1 / Σ w² over the normalised particle weights.
  double effectiveSampleSize() const;
  std::size_t particleCount() const { return params_.particles; }
  /// How many of the particles are distinct: equal particles are kept and stepped once, and a
  /// step that samples nothing (every gaussian kept unsampled) leaves them equal.
  std::size_t distinctParticles() const;
  /// Steps taken since construction.
  std::size_t steps() const { return steps_; }

 private:
  /// Instance-probability answers of `goal`, which binds Instance and P per answer.
  std::vector<QueryAnswer> answersOf(const std::string& goal) const;

  std::string model_;
  Params params_;
  std::size_t steps_ = 0;
};

}  // namespace anchorlab::reasoning
