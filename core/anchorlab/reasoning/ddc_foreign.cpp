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

State& state() {
  static State s;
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
  PL_register_foreign_in_module("ddc_foreign", "ddc_mvn_sample", 3,
                                reinterpret_cast<pl_function_t>(mvnSample), 0);
  PL_register_foreign_in_module("ddc_foreign", "ddc_mvn_density", 4,
                                reinterpret_cast<pl_function_t>(mvnDensity), 0);
}

}  // namespace anchorlab::reasoning
