#include "placecover/placement/set_cover.hpp"

#include <CbcHeuristic.hpp>
#include <CbcHeuristicFPump.hpp>
#include <CbcHeuristicGreedy.hpp>
#include <CbcHeuristicLocal.hpp>
#include <CbcModel.hpp>
#include <CglGomory.hpp>
#include <CglKnapsackCover.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <CglProbing.hpp>
#include <CglZeroHalf.hpp>
#include <CoinHelperFunctions.hpp>
#include <CoinMessageHandler.hpp>
#include <CoinTypes.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <mutex>
#include <queue>
#include <string>
#include <utility>

#include "placecover/core/error.hpp"

namespace placecover::placement {
namespace {

constexpr int kSeed = 1234567;

void checkSizes(const char* function, const std::vector<Bitset>& sets, std::size_t universe) {
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (sets[i].size() != universe) {
      throw InvalidArgument(std::string(function) + ": expected set " + std::to_string(i) +
                            " of size " + std::to_string(universe) + ", got " +
                            std::to_string(sets[i].size()));
    }
  }
}

std::size_t coveredBy(const std::vector<Bitset>& sets, const std::vector<int>& chosen,
                      std::size_t universe) {
  Bitset u(universe);
  for (int s : chosen) {
    for (int e : sets[static_cast<std::size_t>(s)].ids()) u.set(static_cast<std::size_t>(e));
  }
  return u.count();
}

void silence(OsiClpSolverInterface& solver) {
  solver.messageHandler()->setLogLevel(0);
  solver.getModelPtr()->messageHandler()->setLogLevel(0);
  solver.setHintParam(OsiDoReducePrint, true, OsiHintTry);
}

/// The CBC model of the (partial) cover and its solution.
struct CbcOutcome {
  bool optimal = false;
  double bound = 0.0;
  std::vector<int> chosen;  ///< empty when CBC found nothing better than the incumbent
};

using Clock = std::chrono::steady_clock;

/// @param cols indices of the non-empty sets (the x columns, in order)
/// @param row_of row of each coverable element, -1 for the others
/// @param deadline end of the time budget (root LP and branch and bound)
CbcOutcome runCbc(const std::vector<Bitset>& sets, const std::vector<int>& cols,
                  const std::vector<int>& row_of, std::size_t num_rows, std::size_t required,
                  const std::vector<int>& greedy, bool partial, Clock::time_point deadline) {
  const std::size_t nx = cols.size();
  const std::size_t ny = partial ? num_rows : 0;
  const std::size_t ncols = nx + ny;
  const double inf = COIN_DBL_MAX;

  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value;
  for (int s : cols) {
    for (int e : sets[static_cast<std::size_t>(s)].ids()) {
      index.push_back(row_of[static_cast<std::size_t>(e)]);
      value.push_back(partial ? -1.0 : 1.0);
    }
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
  // y_e: +1 in its linking row y_e - sum x_s <= 0 and in the count row sum y_e >= required.
  for (std::size_t r = 0; r < ny; ++r) {
    index.push_back(static_cast<int>(r));
    value.push_back(1.0);
    index.push_back(static_cast<int>(num_rows));
    value.push_back(1.0);
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
  const std::size_t nrows = partial ? num_rows + 1 : num_rows;
  std::vector<double> col_lb(ncols, 0.0);
  std::vector<double> col_ub(ncols, 1.0);
  std::vector<double> obj(ncols, 0.0);
  std::fill(obj.begin(), obj.begin() + static_cast<std::ptrdiff_t>(nx), 1.0);
  std::vector<double> row_lb(nrows, partial ? -inf : 1.0);
  std::vector<double> row_ub(nrows, partial ? 0.0 : inf);
  if (partial) {
    row_lb[num_rows] = static_cast<double>(required);
    row_ub[num_rows] = inf;
  }

  OsiClpSolverInterface solver;
  silence(solver);
  solver.getModelPtr()->setRandomSeed(kSeed);
  solver.loadProblem(static_cast<int>(ncols), static_cast<int>(nrows), start.data(), index.data(),
                     value.data(), col_lb.data(), col_ub.data(), obj.data(), row_lb.data(),
                     row_ub.data());
  for (std::size_t j = 0; j < nx; ++j) solver.setInteger(static_cast<int>(j));

  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  if (auto* clp = dynamic_cast<OsiClpSolverInterface*>(model.solver())) silence(*clp);
  model.setNumberThreads(0);
  model.setRandomSeed(kSeed);
  model.setUseElapsedTime(true);

  CglProbing probing;
  probing.setUsingObjective(1);
  probing.setMaxPass(1);
  probing.setMaxPassRoot(3);
  probing.setMaxProbe(10);
  probing.setMaxProbeRoot(50);
  probing.setMaxLook(10);
  probing.setMaxLookRoot(50);
  probing.setRowCuts(3);
  CglGomory gomory;
  gomory.setLimit(300);
  CglZeroHalf zero_half;
  CglKnapsackCover knapsack;
  CglMixedIntegerRounding2 mir;
  model.addCutGenerator(&probing, -1, "Probing");
  model.addCutGenerator(&gomory, -1, "Gomory");
  model.addCutGenerator(&zero_half, -1, "ZeroHalf");
  model.addCutGenerator(&knapsack, -1, "KnapsackCover");
  model.addCutGenerator(&mir, -1, "MixedIntegerRounding2");

  CbcRounding rounding(model);
  CbcHeuristicGreedyCover greedy_cover(model);
  CbcHeuristicLocal local(model);
  CbcHeuristicFPump pump(model);
  for (CbcHeuristic* h :
       std::initializer_list<CbcHeuristic*>{&rounding, &greedy_cover, &local, &pump}) {
    h->setSeed(kSeed);
    model.addHeuristic(h);
  }

  // The greedy cover as the first incumbent: x from greedy, y_e = 1 where it covers e.
  std::vector<double> start_solution(ncols, 0.0);
  {
    std::vector<int> col_of(sets.size(), -1);
    for (std::size_t j = 0; j < nx; ++j) {
      col_of[static_cast<std::size_t>(cols[j])] = static_cast<int>(j);
    }
    for (int s : greedy) {
      start_solution[static_cast<std::size_t>(col_of[static_cast<std::size_t>(s)])] = 1.0;
      if (!partial) continue;
      for (int e : sets[static_cast<std::size_t>(s)].ids()) {
        start_solution[nx + static_cast<std::size_t>(row_of[static_cast<std::size_t>(e)])] = 1.0;
      }
    }
  }
  model.setBestSolution(start_solution.data(), static_cast<int>(ncols),
                        static_cast<double>(greedy.size()), true);

  const auto remaining = [&]() {
    return std::chrono::duration<double>(deadline - Clock::now()).count();
  };
  CbcOutcome out;
  out.bound = -inf;
  // The root LP of the partial form can take long: bound it by the budget too.
  auto* clp = dynamic_cast<OsiClpSolverInterface*>(model.solver());
  if (clp != nullptr) clp->getModelPtr()->setMaximumWallSeconds(std::max(remaining(), 1e-3));
  // Primal simplex solves the partial form's degenerate root LP about twice as fast as dual.
  if (partial) model.solver()->setHintParam(OsiDoDualInInitial, false, OsiHintDo);
  model.initialSolve();
  if (clp != nullptr) clp->getModelPtr()->setMaximumWallSeconds(-1.0);
  // Stopped by the budget: keep the greedy cover. (Otherwise the LP may also have hit the
  // incumbent's cutoff, which branchAndBound turns into a proof.)
  if (model.solver()->isIterationLimitReached()) return out;
  if (model.solver()->isProvenOptimal()) out.bound = model.solver()->getObjValue();
  if (remaining() <= 0.0) return out;
  model.setMaximumSeconds(remaining());
  model.branchAndBound();

  out.optimal = model.isProvenOptimal();
  out.bound = model.getBestPossibleObjValue();
  const double* best = model.bestSolution();
  if (best != nullptr && model.getObjValue() < static_cast<double>(greedy.size()) - 0.5) {
    for (std::size_t j = 0; j < nx; ++j) {
      if (best[j] > 0.5) out.chosen.push_back(cols[j]);
    }
  }
  return out;
}

}  // namespace

const char* toString(SetCoverStatus s) {
  switch (s) {
    case SetCoverStatus::kOptimal:
      return "optimal";
    case SetCoverStatus::kTimeLimit:
      return "time limit";
    case SetCoverStatus::kEmpty:
      return "empty";
  }
  return "unknown";
}

std::vector<int> greedySetCover(const std::vector<Bitset>& sets, std::size_t universe,
                                std::size_t required) {
  checkSizes("greedySetCover", sets, universe);
  std::vector<int> picked;
  if (required == 0) return picked;
  // Lazy greedy: gains only shrink, so a stale heap key bounds the true one. Key (gain, -index)
  // breaks ties towards the lowest index.
  using Key = std::pair<std::size_t, int>;
  std::priority_queue<Key> heap;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::size_t c = sets[i].count();
    if (c > 0) heap.emplace(c, -static_cast<int>(i));
  }
  Bitset covered(universe);
  Bitset scratch(universe);
  std::size_t num_covered = 0;
  while (num_covered < required && !heap.empty()) {
    const auto [stale, neg] = heap.top();
    heap.pop();
    const auto i = static_cast<std::size_t>(-neg);
    scratch = sets[i];
    scratch.subtract(covered);
    const std::size_t gain = scratch.count();
    if (gain == 0) continue;
    if (!heap.empty() && Key(gain, neg) < heap.top()) {
      heap.emplace(gain, neg);
      continue;
    }
    picked.push_back(static_cast<int>(i));
    for (int e : scratch.ids()) covered.set(static_cast<std::size_t>(e));
    num_covered += gain;
  }
  return picked;
}

SetCoverResult solveSetCover(const std::vector<Bitset>& sets, std::size_t universe,
                             const SetCoverSettings& settings) {
  const auto t0 = Clock::now();
  if (!(settings.coverage > 0.0 && settings.coverage <= 1.0)) {
    throw InvalidArgument("solveSetCover: expected coverage in (0, 1], got " +
                          std::to_string(settings.coverage));
  }
  if (!(settings.time_limit_s > 0.0)) {
    throw InvalidArgument("solveSetCover: expected time_limit_s > 0, got " +
                          std::to_string(settings.time_limit_s));
  }
  checkSizes("solveSetCover", sets, universe);

  SetCoverResult res;
  const auto finish = [&]() {
    res.runtime_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return res;
  };

  Bitset coverable(universe);
  std::vector<int> cols;  // non-empty sets
  std::size_t largest = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::size_t c = sets[i].count();
    if (c == 0) continue;
    cols.push_back(static_cast<int>(i));
    largest = std::max(largest, c);
    for (int e : sets[i].ids()) coverable.set(static_cast<std::size_t>(e));
  }
  res.coverable = coverable.count();
  if (res.coverable == 0) {
    res.status = SetCoverStatus::kEmpty;
    return finish();
  }
  const double want = std::ceil(settings.coverage * static_cast<double>(res.coverable) - 1e-9);
  res.required = std::min(res.coverable, static_cast<std::size_t>(std::max(0.0, want)));

  const std::vector<int> greedy = greedySetCover(sets, universe, res.required);
  res.greedy_count = static_cast<int>(greedy.size());
  if (res.required == 0) {
    res.status = SetCoverStatus::kOptimal;
    return finish();
  }

  std::vector<int> row_of(universe, -1);
  std::size_t num_rows = 0;
  for (int e : coverable.ids()) row_of[static_cast<std::size_t>(e)] = static_cast<int>(num_rows++);

  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(
               std::chrono::duration<double>(std::min(settings.time_limit_s, 1e9)));
  CbcOutcome out;
  {
    // CBC draws from process-wide random state (CoinDrand48): serialise solves and reseed it so
    // each solve sees the same sequence.
    static std::mutex cbc_mutex;
    const std::lock_guard<std::mutex> lock(cbc_mutex);
    CoinSeedRandom(kSeed);
    out = runCbc(sets, cols, row_of, num_rows, res.required, greedy, settings.coverage < 1.0,
                 deadline);
  }

  res.chosen = out.chosen;
  if (res.chosen.empty() || coveredBy(sets, res.chosen, universe) < res.required) {
    res.chosen = greedy;
  }
  std::sort(res.chosen.begin(), res.chosen.end());
  res.covered = coveredBy(sets, res.chosen, universe);

  const auto n = static_cast<int>(res.chosen.size());
  // A trivial bound backs CBC's when it stopped before the root LP bound was known.
  const auto trivial = static_cast<int>((res.required + largest - 1) / largest);
  double bound = trivial;
  if (std::isfinite(out.bound)) bound = std::max(bound, std::ceil(out.bound - 1e-6));
  res.lower_bound = static_cast<int>(std::min(bound, static_cast<double>(n)));
  // A bound that meets the incumbent proves it optimal even when CBC stopped first.
  res.status =
      out.optimal || res.lower_bound == n ? SetCoverStatus::kOptimal : SetCoverStatus::kTimeLimit;
  return finish();
}

}  // namespace placecover::placement
