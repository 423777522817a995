#include "core/optimize/genetic_algorithm.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "core/optimize/population.h"

namespace psoloc {
namespace {

// The worst individual keeps this fraction of the fitness range as roulette
// weight, so it can still be selected (the diversity the adaptive mutation relies on).
constexpr double kRouletteFloor = 0.01;

// Linear map between a gene (an unsigned integer of `bits` bits, optionally Gray
// coded) and a coordinate. Non-periodic dimensions cover [lower, upper] with
// 2^bits - 1 steps; periodic ones use 2^bits steps over [lower, upper), because
// upper is the same angle as lower.
class GeneCodec {
 public:
  GeneCodec(const BoxGeometry& box, int bits, bool gray)
      : box_(box), levels_(std::ldexp(1.0, bits)), gray_(gray) {}

  double decode(int d, uint32_t gene) const {
    const uint32_t level = gray_ ? from_gray(gene) : gene;
    return box_.lower(d) + box_.width(d) * static_cast<double>(level) / steps(d);
  }
  uint32_t encode(int d, double value) const {
    double k = std::round((value - box_.lower(d)) / box_.width(d) * steps(d));
    if (box_.periodic(d) && k >= levels_) k -= levels_;
    const auto level = static_cast<uint32_t>(std::clamp(k, 0.0, levels_ - 1.0));
    return gray_ ? level ^ (level >> 1) : level;
  }

 private:
  double steps(int d) const { return box_.periodic(d) ? levels_ : levels_ - 1.0; }
  static uint32_t from_gray(uint32_t gray) {
    for (int shift = 1; shift < 32; shift <<= 1) gray ^= gray >> shift;
    return gray;
  }

  const BoxGeometry& box_;
  double levels_;
  bool gray_;
};

// Single-point crossover of two chromosomes of `dims` genes; the cut is after
// `point` bits counted from the most significant bit of gene 0.
void crossover(const uint32_t* a, const uint32_t* b, int dims, int bits, int point,
               uint32_t* child_ab, uint32_t* child_ba) {
  const int split = point / bits;
  for (int d = 0; d < dims; ++d) {
    if (d < split) {
      child_ab[d] = a[d];
      child_ba[d] = b[d];
    } else if (d > split) {
      child_ab[d] = b[d];
      child_ba[d] = a[d];
    } else {
      const int tail_bits = bits - point % bits;  // bits of this gene taken from the other parent
      const auto tail = static_cast<uint32_t>((uint64_t{1} << tail_bits) - 1);
      child_ab[d] = (a[d] & ~tail) | (b[d] & tail);
      child_ba[d] = (b[d] & ~tail) | (a[d] & tail);
    }
  }
}

// Bit-flip mutation of every bit of `count` chromosomes with probability `rate`.
// Draws the gap to the next flipped bit from the geometric distribution instead
// of one Bernoulli draw per bit: the same distribution, ~L * pm draws instead of L.
void mutate(uint32_t* genes, int64_t count, int dims, int bits, double rate, Rng& rng) {
  if (rate <= 0.0) return;
  const int64_t total = count * dims * bits;
  const double log_keep = std::log1p(-std::min(rate, 1.0));
  auto gap = [&]() -> int64_t {
    if (rate >= 1.0) return 0;
    const double skip = std::floor(std::log(1.0 - rng.uniform()) / log_keep);
    return skip < static_cast<double>(total) ? static_cast<int64_t>(skip) : total;
  };
  for (int64_t bit = gap(); bit < total; bit += 1 + gap()) {
    const int64_t gene = bit / bits;  // genes are stored chromosome after chromosome
    const int within = static_cast<int>(bit % bits);
    genes[gene] ^= uint32_t{1} << (bits - 1 - within);
  }
}

// Roulette wheel for minimization: weight = (worst - f) + kRouletteFloor * (worst - best).
// Non-finite fitness gets weight 0; if all weights vanish the wheel is uniform.
void build_roulette(const Eigen::VectorXd& fitness, std::vector<double>& cumulative) {
  double best = std::numeric_limits<double>::infinity();
  double worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < fitness.size(); ++i) {
    if (!std::isfinite(fitness[i])) continue;
    best = std::min(best, fitness[i]);
    worst = std::max(worst, fitness[i]);
  }
  const bool uniform = !(worst > best);
  const double floor = kRouletteFloor * (worst - best);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < fitness.size(); ++i) {
    if (uniform) {
      sum += 1.0;
    } else if (std::isfinite(fitness[i])) {
      sum += (worst - fitness[i]) + floor;
    }
    cumulative[static_cast<size_t>(i)] = sum;
  }
}

int spin(const std::vector<double>& cumulative, Rng& rng) {
  const double target = rng.uniform() * cumulative.back();
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
  return static_cast<int>(
      std::min<std::ptrdiff_t>(it - cumulative.begin(), std::ssize(cumulative) - 1));
}

// Mean of the finite entries; +inf when there are none.
double finite_mean(const double* values, int count) {
  double sum = 0.0;
  int finite = 0;
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) continue;
    sum += values[i];
    ++finite;
  }
  return finite > 0 ? sum / finite : std::numeric_limits<double>::infinity();
}

}  // namespace

double adapt_mutation_rate(double mutation_rate, std::span<const double> generation_means,
                           const GaConfig& config) {
  const size_t g = generation_means.size();
  if (g < 6) return mutation_rate;
  // Every generation after the first has NP - E evaluations, so the average over
  // all evaluations of three generations is the average of their means.
  const double older =
      (generation_means[g - 6] + generation_means[g - 5] + generation_means[g - 4]) / 3.0;
  const double recent =
      (generation_means[g - 3] + generation_means[g - 2] + generation_means[g - 1]) / 3.0;
  const double adapted = recent >= older ? mutation_rate * config.mutation_factor
                                         : mutation_rate / config.mutation_factor;
  return std::clamp(adapted, config.min_mutation_rate, config.max_mutation_rate);
}

OptimizationResult GeneticAlgorithm::minimize(const OptimizationProblem& problem,
                                              uint64_t seed) const {
  if (!check_run_inputs(name(), problem, stopping_, validate(config_))) return invalid_result();

  const BoxGeometry box(problem.box);
  const GeneCodec codec(box, config_.bits_per_gene, config_.gray_code);
  const int dims = box.dimensions();
  const int bits = config_.bits_per_gene;
  const int chromosome_bits = dims * bits;
  const int n = config_.population;
  const int elites = config_.elites;
  const int offspring = n - elites;
  Rng rng(seed);

  // Current and next generation; individual i's genes are genes[i * dims .. + dims).
  std::vector<uint32_t> genes(static_cast<size_t>(n * dims));
  std::vector<uint32_t> next_genes(genes.size());
  std::vector<uint32_t> spare_child(static_cast<size_t>(dims));
  Eigen::MatrixXd position(dims, n);
  Eigen::MatrixXd next_position(dims, n);
  Eigen::VectorXd fitness(n);
  Eigen::VectorXd next_fitness(n);
  std::vector<double> roulette(static_cast<size_t>(n));
  std::vector<int> order(static_cast<size_t>(n));
  std::vector<double> generation_means;
  generation_means.reserve(static_cast<size_t>(stopping_.max_iterations) + 1);

  // Algorithm 2 lines 1-2; individuals are quantized to their genes first, so
  // every scored position is one the encoding can represent.
  sample_initial_population(problem, box, rng, position);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dims; ++d) {
      uint32_t& gene = genes[static_cast<size_t>(i * dims + d)];
      gene = codec.encode(d, position(d, i));
      position(d, i) = codec.decode(d, gene);
    }
  }
  evaluate_batch(problem, position, fitness.data());
  generation_means.push_back(finite_mean(fitness.data(), n));

  OptimizationResult result;
  result.evaluations = n;
  result.convergence.reserve(static_cast<size_t>(stopping_.max_iterations));
  int best_index = argmin(fitness);
  Eigen::VectorXd best = position.col(best_index);
  double best_fitness = fitness[best_index];
  double mutation_rate = config_.initial_mutation_rate;
  StallDetector stall(stopping_, best_fitness);

  const auto fitter = [&](int a, int b) { return better(fitness[a], fitness[b]); };
  for (int generation = 0; generation < stopping_.max_iterations; ++generation) {
    // Elitism: the E best carry over unchanged into slots 0 .. E-1.
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + elites, order.end(), fitter);
    for (int e = 0; e < elites; ++e) {
      const int source = order[static_cast<size_t>(e)];
      std::copy_n(&genes[static_cast<size_t>(source * dims)], dims,
                  &next_genes[static_cast<size_t>(e * dims)]);
      next_position.col(e) = position.col(source);
      next_fitness[e] = fitness[source];
    }

    // Selection and crossover into slots E .. NP-1 (Algorithm 2 lines 4-6).
    build_roulette(fitness, roulette);
    for (int k = 0; k < offspring; k += 2) {
      const uint32_t* a = &genes[static_cast<size_t>(spin(roulette, rng) * dims)];
      const uint32_t* b = &genes[static_cast<size_t>(spin(roulette, rng) * dims)];
      uint32_t* child_ab = &next_genes[static_cast<size_t>((elites + k) * dims)];
      uint32_t* child_ba = k + 1 < offspring ? child_ab + dims : spare_child.data();
      if (chromosome_bits >= 2 && rng.bernoulli(config_.crossover_rate)) {
        const int point =
            1 + static_cast<int>(rng.uniform_index(static_cast<uint64_t>(chromosome_bits - 1)));
        crossover(a, b, dims, bits, point, child_ab, child_ba);
      } else {
        std::copy_n(a, dims, child_ab);
        std::copy_n(b, dims, child_ba);
      }
    }
    mutate(&next_genes[static_cast<size_t>(elites * dims)], offspring, dims, bits, mutation_rate,
           rng);

    // Decode and score the offspring in one call (lines 7-8).
    for (int i = elites; i < n; ++i) {
      for (int d = 0; d < dims; ++d) {
        next_position(d, i) = codec.decode(d, next_genes[static_cast<size_t>(i * dims + d)]);
      }
    }
    evaluate_batch(problem, next_position.rightCols(offspring), next_fitness.data() + elites);
    result.evaluations += offspring;

    // Lines 9-10: elites + offspring form the next generation.
    genes.swap(next_genes);
    position.swap(next_position);
    fitness.swap(next_fitness);
    for (int i = elites; i < n; ++i) {
      if (better(fitness[i], best_fitness)) {
        best_fitness = fitness[i];
        best = position.col(i);
      }
    }

    // Line 11: Eq. (1) over all evaluations of the recent generations.
    generation_means.push_back(finite_mean(fitness.data() + elites, offspring));
    mutation_rate = adapt_mutation_rate(mutation_rate, generation_means, config_);

    ++result.iterations;
    result.convergence.push_back(best_fitness);
    if (stall.should_stop(best_fitness)) break;
  }

  result.best = std::move(best);
  result.best_fitness = best_fitness;
  result.memory = position;
  result.memory_fitness = fitness;
  result.final_population = std::move(position);
  result.final_fitness = std::move(fitness);
  return result;
}

}  // namespace psoloc
