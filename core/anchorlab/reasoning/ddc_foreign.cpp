#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <SWI-Prolog.h>

#include <anchorlab/reasoning/ddc_foreign.hpp>

namespace anchorlab::reasoning {
namespace {

// A covariance and its lower Cholesky factor, row-major n x n (upper part zero).
struct Factor {
  std::vector<double> cov;
  std::vector<double> lower;
  std::size_t n = 0;
  // Product of the diagonal of the factor: the square root of det(Cov).
  double sqrt_det = 1.0;
};

// Few distinct covariances per model, so a short list searched from the newest is enough; it is
// bounded so that models computing a covariance per particle do not grow it without end.
constexpr std::size_t kCacheSize = 16;

struct State {
  std::mt19937_64 generator{1};
  // Box-Muller gives normals in pairs: the second waits here for the next draw.
  bool has_spare = false;
  double spare = 0.0;
  std::vector<Factor> cache;  // newest last
  std::vector<double> mean, cov, x, z;
};

// One per thread: the filter's blocks may be stepped on several Prolog threads, each drawing
// from its own stream (ddc_rng_seed/1 seeds it per particle group).
State& state() {
  thread_local State s;
  return s;
}

// The numbers of a proper list into `out`; false for anything else (a partial list, a non-number).
bool readNumbers(term_t list, std::vector<double>& out) {
  out.clear();
  const term_t tail = PL_copy_term_ref(list);
  const term_t head = PL_new_term_ref();
  double value = 0.0;
  while (PL_get_list(tail, head, tail)) {
    if (!PL_get_float(head, &value)) {
      return false;
    }
    out.push_back(value);
  }
  return PL_get_nil(tail);
}

// The factor for the state's covariance (n x n), computed on a miss; nullptr when it is not
// positive definite.
const Factor* factorOf(State& s, std::size_t n) {
  for (std::size_t i = s.cache.size(); i-- > 0;) {
    if (s.cache[i].n == n && s.cache[i].cov == s.cov) {
      return &s.cache[i];
    }
  }
  Factor f;
  f.n = n;
  f.cov = s.cov;
  f.lower.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      // The sums in the order of the Prolog definition (ddc_distributions.pl), so that both
      // give the same factor to the last bit.
      double sum = 0.0;
      if (i == j) {
        for (std::size_t k = 0; k < j; ++k) {
          sum += f.lower[i * n + k] * f.lower[i * n + k];
        }
      } else {
        for (std::size_t k = j; k-- > 0;) {
          sum += f.lower[i * n + k] * f.lower[j * n + k];
        }
      }
      const double a = s.cov[i * n + j];
      if (i == j) {
        const double d = a - sum;
        if (!(d > 0)) {
          return nullptr;
        }
        f.lower[i * n + i] = std::sqrt(d);
      } else {
        f.lower[i * n + j] = (a - sum) / f.lower[j * n + j];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    f.sqrt_det *= f.lower[i * n + i];
  }
  if (s.cache.size() == kCacheSize) {
    s.cache.erase(s.cache.begin());
  }
  s.cache.push_back(std::move(f));
  return &s.cache.back();
}

// Mean and covariance arguments read into the state; the factor, or nullptr when malformed.
const Factor* readGaussian(State& s, term_t mean, term_t cov) {
  if (!readNumbers(mean, s.mean) || s.mean.empty() || !readNumbers(cov, s.cov) ||
      s.cov.size() != s.mean.size() * s.mean.size()) {
    return nullptr;
  }
  return factorOf(s, s.mean.size());
}

double uniform01(State& s) {
  return static_cast<double>(s.generator() >> 11) * 0x1.0p-53;
}

double standardNormal(State& s) {
  if (s.has_spare) {
    s.has_spare = false;
    return s.spare;
  }
  const double u1 = std::max(uniform01(s), 1.0e-300);
  const double u2 = uniform01(s);
  const double r = std::sqrt(-2.0 * std::log(u1));
  s.spare = r * std::sin(2.0 * M_PI * u2);
  s.has_spare = true;
  return r * std::cos(2.0 * M_PI * u2);
}

bool unifyNumbers(term_t result, const std::vector<double>& values) {
  const term_t list = PL_new_term_ref();
  PL_put_nil(list);
  const term_t head = PL_new_term_ref();
  for (std::size_t i = values.size(); i-- > 0;) {
    if (!PL_put_float(head, values[i]) || !PL_cons_list(list, head, list)) {
      return false;
    }
  }
  return PL_unify(result, list);
}

foreign_t mvnSeed(term_t seed) {
  int64_t value = 0;
  if (!PL_get_int64_ex(seed, &value)) {
    return FALSE;
  }
  State& s = state();
  s.generator.seed(static_cast<std::uint64_t>(value));
  s.has_spare = false;
  return TRUE;
}

// SplitMix64's finaliser: spreads a seed over all 64 bits, so that nearby seeds (particle
// groups 3 and 4 of one step) start unrelated streams.
std::uint64_t mixed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

foreign_t rngSeed(term_t parts) {
  // A list of integers (seed, step, group, copy): each folded into the seed in turn.
  const term_t tail = PL_copy_term_ref(parts);
  const term_t head = PL_new_term_ref();
  std::uint64_t seed = 0x2545f4914f6cdd1dULL;
  int64_t value = 0;
  while (PL_get_list(tail, head, tail)) {
    if (!PL_get_int64_ex(head, &value)) {
      return FALSE;
    }
    seed = mixed(seed ^ static_cast<std::uint64_t>(value));
  }
  State& s = state();
  s.generator.seed(seed);
  s.has_spare = false;
  return TRUE;
}

foreign_t randomFloat(term_t value) {
  return PL_unify_float(value, uniform01(state()));
}

// A number or a list of numbers as a vector; a number is one component.
bool readVector(term_t t, std::vector<double>& out) {
  double x = 0.0;
  if (PL_is_number(t) && PL_get_float(t, &x)) {
    out.assign(1, x);
    return true;
  }
  return readNumbers(t, out) && !out.empty();
}

bool unifyVector(term_t result, const std::vector<double>& values, bool scalar) {
  return scalar ? PL_unify_float(result, values[0]) : unifyNumbers(result, values);
}

// Solves L L^T x = b in place (L lower, row-major n x n).
void choleskySolve(const std::vector<double>& lower, std::size_t n, double* b) {
  for (std::size_t i = 0; i < n; ++i) {
    double sum = b[i];
    for (std::size_t k = 0; k < i; ++k) {
      sum -= lower[i * n + k] * b[k];
    }
    b[i] = sum / lower[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {
    double sum = b[i];
    for (std::size_t k = i + 1; k < n; ++k) {
      sum -= lower[k * n + i] * b[k];
    }
    b[i] = sum / lower[i * n + i];
  }
}

// The lower Cholesky factor of the n x n matrix `a`; false when it is not positive definite.
bool choleskyOf(const std::vector<double>& a, std::size_t n, std::vector<double>& lower) {
  lower.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      double sum = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) {
        sum -= lower[i * n + k] * lower[j * n + k];
      }
      if (i == j) {
        if (!(sum > 0)) {
          return false;
        }
        lower[i * n + i] = std::sqrt(sum);
      } else {
        lower[i * n + j] = sum / lower[j * n + j];
      }
    }
  }
  return true;
}

// ddc_gauss_condition(+M, +S, +R, +Y, -P, -M1, -S1): the prior N(M, S) of a state observed as
// Y = X + noise N(0, R). P is the density of Y (N(Y; M, S + R)); N(M1, S1) the posterior, the
// Kalman update with gain K = S (S + R)^-1.
foreign_t gaussCondition(term_t m, term_t s_term, term_t r, term_t y, term_t p, term_t m1,
                         term_t s1) {
  std::vector<double> mean, prior, noise, obs;
  if (!readVector(m, mean) || !readVector(s_term, prior) || !readVector(r, noise) ||
      !readVector(y, obs)) {
    return FALSE;
  }
  const std::size_t n = mean.size();
  if (prior.size() != n * n || noise.size() != n * n || obs.size() != n) {
    return FALSE;
  }
  std::vector<double> innovation_cov(n * n), lower;
  for (std::size_t i = 0; i < n * n; ++i) {
    innovation_cov[i] = prior[i] + noise[i];
  }
  if (!choleskyOf(innovation_cov, n, lower)) {
    return FALSE;
  }
  std::vector<double> diff(n), solved(n);
  for (std::size_t i = 0; i < n; ++i) {
    diff[i] = obs[i] - mean[i];
  }
  solved = diff;
  choleskySolve(lower, n, solved.data());
  double quad = 0.0, sqrt_det = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    quad += diff[i] * solved[i];
    sqrt_det *= lower[i * n + i];
  }
  const double density =
      std::exp(-quad / 2) / (std::pow(2 * M_PI, static_cast<double>(n) / 2) * sqrt_det);
  // Posterior mean M + S (S + R)^-1 (Y - M); covariance S - S (S + R)^-1 S, made symmetric.
  std::vector<double> post_mean(mean), post_cov(prior), column(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      post_mean[i] += prior[i * n + k] * solved[k];
    }
  }
  std::vector<double> inv_times_prior(n * n);  // (S + R)^-1 S, column by column
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      column[i] = prior[i * n + j];
    }
    choleskySolve(lower, n, column.data());
    for (std::size_t i = 0; i < n; ++i) {
      inv_times_prior[i * n + j] = column[i];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      double sum = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        sum += prior[i * n + k] * inv_times_prior[k * n + j];
      }
      post_cov[i * n + j] -= sum;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const double avg = 0.5 * (post_cov[i * n + j] + post_cov[j * n + i]);
      post_cov[i * n + j] = post_cov[j * n + i] = avg;
    }
  }
  const bool scalar = PL_is_number(m);
  return PL_unify_float(p, density) && unifyVector(m1, post_mean, scalar) &&
         unifyVector(s1, post_cov, scalar);
}

foreign_t mvnSample(term_t mean, term_t cov, term_t value) {
  State& s = state();
  const Factor* f = readGaussian(s, mean, cov);
  if (f == nullptr) {
    return FALSE;
  }
  const std::size_t n = f->n;
  s.z.resize(n);
  for (double& zi : s.z) {
    zi = standardNormal(s);
  }
  s.x.assign(s.mean.begin(), s.mean.end());
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t k = i + 1; k-- > 0;) {
      sum += f->lower[i * n + k] * s.z[k];
    }
    s.x[i] += sum;
  }
  return unifyNumbers(value, s.x);
}

foreign_t mvnDensity(term_t mean, term_t cov, term_t x, term_t density) {
  State& s = state();
  const Factor* f = readGaussian(s, mean, cov);
  if (f == nullptr || !readNumbers(x, s.x) || s.x.size() != f->n) {
    return FALSE;
  }
  const std::size_t n = f->n;
  // Forward substitution L y = x - mean; the quadratic form is |y|^2.
  s.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t k = i; k-- > 0;) {
      sum += s.z[k] * f->lower[i * n + k];
    }
    s.z[i] = ((s.x[i] - s.mean[i]) - sum) / f->lower[i * n + i];
  }
  double quad = 0.0;
  for (std::size_t k = n; k-- > 0;) {
    quad += s.z[k] * s.z[k];
  }
  const double p =
      std::exp(-quad / 2) / (std::pow(2 * M_PI, static_cast<double>(n) / 2) * f->sqrt_det);
  return PL_unify_float(density, p);
}

}  // namespace

void registerDdcForeign() {
  PL_register_foreign_in_module("ddc_foreign", "ddc_mvn_seed", 1,
                                reinterpret_cast<pl_function_t>(mvnSeed), 0);
  PL_register_foreign_in_module("ddc_foreign", "ddc_rng_seed", 1,
                                reinterpret_cast<pl_function_t>(rngSeed), 0);
  PL_register_foreign_in_module("ddc_foreign", "ddc_random_float", 1,
                                reinterpret_cast<pl_function_t>(randomFloat), 0);
  PL_register_foreign_in_module("ddc_foreign", "ddc_gauss_condition", 7,
                                reinterpret_cast<pl_function_t>(gaussCondition), 0);
  PL_register_foreign_in_module("ddc_foreign", "ddc_mvn_sample", 3,
                                reinterpret_cast<pl_function_t>(mvnSample), 0);
  PL_register_foreign_in_module("ddc_foreign", "ddc_mvn_density", 4,
                                reinterpret_cast<pl_function_t>(mvnDensity), 0);
}

}  // namespace anchorlab::reasoning
