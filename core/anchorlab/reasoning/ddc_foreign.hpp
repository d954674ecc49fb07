#pragma once

namespace anchorlab::reasoning {

/// Registers the DDC filter's numeric hot paths as SWI-Prolog foreign predicates in the module
/// `ddc_foreign`; ddc_distributions.pl uses them when they exist and its own Prolog otherwise
/// (so the .pl files still run in a plain `swipl`). Call once, after PL_initialise and before
/// ddc_distributions.pl is loaded. The predicates:
///
/// - `ddc_mvn_seed(+Seed)`: seeds the generator of ddc_mvn_sample/3 (an integer; ddc_seed/1
///   derives it from the Prolog generator it seeds, so one seed repeats both streams).
/// - `ddc_mvn_sample(+Mean, +Cov, -Value)`: a draw of the multivariate gaussian with mean list
///   Mean (n numbers) and covariance Cov (n x n numbers flattened row by row).
/// - `ddc_mvn_density(+Mean, +Cov, +X, -P)`: its density at X.
/// - `ddc_rng_seed(+Parts)`: starts the stream named by a list of integers (the filter's seed,
///   the step, the particle group, the copy), mixed by SplitMix64 into the generator's seed.
/// - `ddc_random_float(-F)`: a uniform draw in [0, 1) from that stream.
/// - `ddc_gauss_condition(+M, +S, +R, +Y, -P, -M1, -S1)`: a gaussian N(M, S) (numbers, or a
///   mean list and a flattened covariance) observed as Y with noise N(0, R): P the density of
///   Y, N(M1, S1) the posterior (the Kalman update). The filter's lazy gaussians use it.
///
/// Both fail, without raising, when an argument is not a list of numbers of the right length
/// or Cov is not positive definite: the Prolog definitions then raise the documented errors.
/// The lower Cholesky factor of each covariance is kept (a few, most recent first): models draw
/// from a handful of covariances thousands of times a step. The generator and the cache are per
/// thread: the filter steps blocks of particles on Prolog threads of their own.
void registerDdcForeign();

}  // namespace anchorlab::reasoning
