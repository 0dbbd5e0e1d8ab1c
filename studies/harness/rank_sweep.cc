#include "studies/harness/rank_sweep.h"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <system_error>

#include "studies/harness/input_error.h"
#include "reference_fem/channel_flow.h"
#include "sph/simulation.h"

namespace studies {

RankSweep::RankSweep(const std::vector<double>& cost, const RunContext& context)
    : rank_(context.rank), ranks_(std::max(1, context.ranks)), owner_(cost.size(), 0), cost_(cost) {
  std::vector<std::size_t> order(cost.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<double> load(std::size_t(ranks_), 0.0);
  for (std::size_t run : order) {
    const int rank = int(std::min_element(load.begin(), load.end()) - load.begin());
    owner_[run] = rank;
    load[std::size_t(rank)] += cost[run];
  }
}

double RankSweep::my_work() const {
  double work = 0.0;
  for (std::size_t k = 0; k < owner_.size(); ++k)
    if (mine(k)) work += cost_[k];
  return work;
}

namespace {

// Every rank's bytes on every rank.
std::vector<std::vector<std::uint8_t>> all_gather(const std::vector<std::uint8_t>& mine, int ranks) {
  if (mine.size() > std::size_t(INT_MAX)) throw std::runtime_error("rank sweep: a rank's results exceed 2 GB");
  int size = int(mine.size());
  std::vector<int> sizes(std::size_t(ranks), 0), offsets(std::size_t(ranks), 0);
  MPI_Allgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
  long total = 0;
  for (int r = 0; r < ranks; ++r) {
    offsets[std::size_t(r)] = int(total);
    total += sizes[std::size_t(r)];
  }
  if (total > long(INT_MAX)) throw std::runtime_error("rank sweep: the results of all ranks exceed 2 GB");
  std::vector<std::uint8_t> everything(std::size_t(std::max(1L, total)));
  MPI_Allgatherv(mine.data(), size, MPI_BYTE, everything.data(), sizes.data(), offsets.data(), MPI_BYTE,
                 MPI_COMM_WORLD);
  std::vector<std::vector<std::uint8_t>> by_rank(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r)
    by_rank[std::size_t(r)].assign(everything.begin() + offsets[std::size_t(r)],
                                   everything.begin() + offsets[std::size_t(r)] + sizes[std::size_t(r)]);
  return by_rank;
}

[[noreturn]] void rethrow(const nlohmann::json& failure) {
  const std::string kind = failure.at("kind"), message = failure.at("message");
  if (kind == "instability") throw sph::InstabilityError(message);
  if (kind == "interrupted") throw Interrupted(failure.at("signal").get<int>(), message);
  if (kind == "input") throw InputError(message);
  if (kind == "solver") throw reference_fem::SolverFailure(message);
  if (kind == "file_system") {
    // The message as the failing rank said it: "cannot write 'FILE'" and the system's reason.
    const std::error_code code(failure.at("code").get<int>(), std::generic_category());
    const std::string reason = ": " + code.message();
    const bool ends_with_reason = message.size() >= reason.size() &&
                                  message.compare(message.size() - reason.size(), reason.size(), reason) == 0;
    throw std::system_error(code, ends_with_reason ? message.substr(0, message.size() - reason.size()) : message);
  }
  throw std::runtime_error(message);
}

}  // namespace

std::vector<nlohmann::json> RankSweep::run(const std::function<nlohmann::json(std::size_t)>& run_one) const {
  std::vector<nlohmann::json> results(owner_.size());
  if (ranks_ == 1) {
    for (std::size_t k = 0; k < owner_.size(); ++k) results[k] = run_one(k);
    return results;
  }
  nlohmann::json ours = {{"results", nlohmann::json::array()}, {"failure", nullptr}};
  auto fail = [&](std::size_t k, const std::string& kind, const std::exception& e, int signal = 0, int code = 0) {
    ours["failure"] = {{"run", k}, {"kind", kind}, {"message", e.what()}, {"signal", signal}, {"code", code}};
  };
  for (std::size_t k = 0; k < owner_.size(); ++k) {
    if (!mine(k)) continue;
    try {
      ours["results"].push_back({{"run", k}, {"result", run_one(k)}});
      continue;
    } catch (const sph::InstabilityError& e) {
      fail(k, "instability", e);
    } catch (const Interrupted& e) {
      fail(k, "interrupted", e, e.signal());
    } catch (const InputError& e) {
      fail(k, "input", e);
    } catch (const reference_fem::SolverFailure& e) {
      fail(k, "solver", e);
    } catch (const std::system_error& e) {
      fail(k, "file_system", e, 0, e.code().value());
    } catch (const std::exception& e) {
      fail(k, "other", e);
    }
    break;
  }

  std::vector<nlohmann::json> failures;  // at most one per rank
  for (const std::vector<std::uint8_t>& bytes : all_gather(nlohmann::json::to_cbor(ours), ranks_)) {
    const nlohmann::json theirs = nlohmann::json::from_cbor(bytes);
    for (const nlohmann::json& r : theirs.at("results")) results.at(r.at("run").get<std::size_t>()) = r.at("result");
    if (!theirs.at("failure").is_null()) failures.push_back(theirs.at("failure"));
  }
  if (failures.empty()) return results;
  // The failure of the lowest-numbered run, with what stopped the other ranks' runs after it (a
  // file system's failure keeps its message as the rank said it).
  std::sort(failures.begin(), failures.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.at("run").get<std::size_t>() < b.at("run").get<std::size_t>();
  });
  nlohmann::json failure = failures.front();
  if (failure.at("kind") != "file_system") {
    std::string message = failure.at("message");
    for (std::size_t k = 1; k < failures.size(); ++k)
      message += "\nanother run of the sweep stopped too (run " +
                 std::to_string(failures[k].at("run").get<std::size_t>() + 1) + " of " +
                 std::to_string(owner_.size()) + "): " + failures[k].at("message").get<std::string>();
    failure["message"] = message;
  }
  rethrow(failure);
}

std::string progress_label(const std::string& study, const RunContext& context) {
  if (context.ranks <= 1) return study;
  return study + " (rank 0 of " + std::to_string(context.ranks) + ": its share of the runs)";
}

nlohmann::json to_json(const RunRecord& record) {
  nlohmann::json j = {{"arrays", nlohmann::json::object()}, {"numbers", nlohmann::json::object()}};
  for (const auto& [name, values] : record.arrays) j["arrays"][name] = values;
  for (const auto& [name, value] : record.numbers) j["numbers"][name] = value;
  return j;
}

RunRecord record_from_json(const nlohmann::json& j) {
  RunRecord record;
  for (const auto& [name, values] : j.at("arrays").items()) record.arrays[name] = values.get<std::vector<double>>();
  for (const auto& [name, value] : j.at("numbers").items()) record.numbers[name] = value.get<double>();
  return record;
}

}  // namespace studies
