// A sweep over MPI ranks (MPI Forum, "MPI: A Message-Passing Interface Standard", version 3.1,
// §3.2 blocking send/receive, §3.8 MPI_Probe, §5.5 MPI_Gatherv): a master–worker loop in which
// every record a worker returns is also its request for the next point (self-scheduling with
// chunks of one point; Polychronopoulos & Kuck 1987).
// MPI's C interface only (its C++ bindings were deprecated in MPI-2.2 and removed in MPI-3).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include "quell/sweep/mpi_sweep.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "quell/base/error.hpp"

namespace quell::sweep {
namespace {

constexpr int kTagReady = 1;   // worker → 0: the first request, no data
constexpr int kTagRecord = 2;  // worker → 0: a finished point's record (and the next request)
constexpr int kTagWork = 3;    // 0 → worker: the point to run (int64)
constexpr int kTagStop = 4;    // 0 → worker: no more points

// Between two polls for a message: short against a point's study (tens of ms and more).
constexpr auto kPollInterval = std::chrono::microseconds(200);

// Native bytes of plain values and length-prefixed arrays (one architecture on every rank).
class Packer {
 public:
  template <class T>
  void put(const T& value) {
    const auto* bytes = reinterpret_cast<const char*>(&value);
    data_.append(bytes, sizeof(T));
  }
  void put_doubles(const std::vector<double>& values) {
    put(std::uint64_t(values.size()));
    data_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  }
  void put_text(const std::string& text) {
    put(std::uint64_t(text.size()));
    data_ += text;
  }
  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::vector<char>& data) : data_(data) {}
  std::size_t remaining() const { return data_.size() - at_; }
  template <class T>
  T get() {
    require(sizeof(T) <= remaining(), "MPI: a truncated record");
    T value;
    std::memcpy(&value, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::vector<double> get_doubles() {
    const auto n = std::size_t(get<std::uint64_t>());
    // Checked before the allocation (the count is the sender's), and no memcpy of an empty
    // vector: its data() may be null, which memcpy must not get even for no bytes.
    require(n <= remaining() / sizeof(double), "MPI: a truncated record");
    std::vector<double> values(n);
    if (n > 0) std::memcpy(values.data(), data_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return values;
  }
  std::string get_text() {
    const auto n = std::size_t(get<std::uint64_t>());
    require(n <= remaining(), "MPI: a truncated record");
    std::string text(data_.data() + at_, n);
    at_ += n;
    return text;
  }

 private:
  const std::vector<char>& data_;
  std::size_t at_ = 0;
};

std::string packed(const PointRecord& r) {
  Packer p;
  p.put(r.point);
  p.put_doubles(r.swept);
  for (const auto& scalar : r.scalars) {
    p.put(std::uint8_t(scalar.has_value()));
    p.put(scalar.value_or(0.0));
  }
  for (const auto& array : r.arrays) p.put_doubles(array);
  p.put(std::uint64_t(r.tracked_kinds.size()));
  for (const std::string& kind : r.tracked_kinds) p.put_text(kind);
  p.put_text(r.error);
  p.put(r.seconds);
  return p.data();
}

PointRecord unpacked(const std::vector<char>& data) {
  Unpacker u(data);
  PointRecord r{.point = u.get<std::int64_t>(), .swept = u.get_doubles()};
  for (auto& scalar : r.scalars) {
    const bool present = u.get<std::uint8_t>() != 0;
    const double value = u.get<double>();
    if (present) scalar = value;
  }
  for (auto& array : r.arrays) array = u.get_doubles();
  const auto kinds = std::size_t(u.get<std::uint64_t>());
  // Each kind holds at least its 8-byte length: a count beyond the record is refused unallocated.
  require(kinds <= u.remaining() / sizeof(std::uint64_t), "MPI: a truncated record");
  r.tracked_kinds.resize(kinds);
  for (std::string& kind : r.tracked_kinds) kind = u.get_text();
  r.error = u.get_text();
  r.seconds = u.get<double>();
  return r;
}

// The next message for this rank from `source` (any: MPI_ANY_SOURCE), received whole. Polled
// (MPI_Iprobe) with a sleep between polls: OpenMPI's blocking MPI_Probe busy-waits, and rank 0,
// which mostly waits, took a whole core from the ranks that compute (16 points of the 5-DOF case
// on 2 cores under `mpirun -n 2`: 3.9 CPU-s against 2.3 for the sweep on one thread).
std::vector<char> receive(int source, MPI_Status& status) {
  for (int arrived = 0;;) {
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (arrived != 0) break;
    std::this_thread::sleep_for(kPollInterval);
  }
  int bytes = 0;
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  std::vector<char> data(std::size_t(bytes > 0 ? bytes : 0));
  MPI_Recv(data.data(), bytes, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return data;
}

void dispatch(const MpiSession& mpi, const std::vector<std::int64_t>& points,
              const std::function<void(PointRecord)>& on_point,
              const std::function<void(const SweepProgress&)>& progress) {
  const double start = MPI_Wtime();
  SweepProgress counts{.total = points.size()};
  std::size_t next = 0;
  for (int active = mpi.size() - 1; active > 0;) {
    MPI_Status status;
    const std::vector<char> data = receive(MPI_ANY_SOURCE, status);
    if (status.MPI_TAG == kTagRecord) {
      PointRecord record = unpacked(data);
      ++counts.done;
      if (!record.error.empty()) ++counts.failed;
      on_point(std::move(record));
      counts.elapsed = MPI_Wtime() - start;
      if (progress) progress(counts);
    }
    if (next < points.size()) {
      const std::int64_t k = points[next++];
      MPI_Send(&k, 1, MPI_INT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
      --active;
    }
  }
}

void work(const SweepCase& sweep_case, const SweepGrid& grid) {
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagReady, MPI_COMM_WORLD);
  for (;;) {
    MPI_Status status;
    const std::vector<char> data = receive(0, status);
    if (status.MPI_TAG == kTagStop) return;
    std::int64_t k = 0;
    std::memcpy(&k, data.data(), sizeof k);
    const std::string record = packed(run_point(sweep_case, grid, Eigen::Index(k)));
    MPI_Send(record.data(), int(record.size()), MPI_BYTE, 0, kTagRecord, MPI_COMM_WORLD);
  }
}

std::string joined(const RankSetup& s) {
  Packer p;
  p.put_text(s.error);
  p.put_text(s.case_file);
  p.put_text(s.case_hash);
  p.put_text(s.grid);
  return p.data();
}

RankSetup split(const std::vector<char>& data) {
  Unpacker u(data);
  RankSetup s;
  s.error = u.get_text();
  s.case_file = u.get_text();
  s.case_hash = u.get_text();
  s.grid = u.get_text();
  return s;
}

// Rank 0's verdict on every rank's setup.
std::string verdict(const std::vector<RankSetup>& ranks) {
  const RankSetup& root = ranks.front();
  if (!root.error.empty()) return root.error;
  for (std::size_t k = 1; k < ranks.size(); ++k)
    if (!ranks[k].error.empty()) return fmt::format("rank {}: {}", k, ranks[k].error);
  for (std::size_t k = 1; k < ranks.size(); ++k) {
    if (ranks[k].case_hash != root.case_hash)
      return fmt::format(
          "the MPI ranks disagree on the case file: rank {} has {} with hash {}, rank 0 {} with "
          "hash {}",
          k, ranks[k].case_file, ranks[k].case_hash, root.case_file, root.case_hash);
    if (ranks[k].grid != root.grid)
      return fmt::format("the MPI ranks disagree on the grid: rank {} has {}, rank 0 {}", k,
                         ranks[k].grid, root.grid);
  }
  return "";
}

}  // namespace

bool mpi_available() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; if it did, the process still ends here
}

void MpiSession::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

std::string mpi_agreement(const MpiSession& mpi, const RankSetup& setup) {
  const std::string mine = joined(setup);
  int length = int(mine.size());
  std::vector<int> lengths(std::size_t(mpi.size()));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(lengths.size());
  int total = 0;
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    offsets[k] = total;
    total += lengths[k];
  }
  std::vector<char> all(std::size_t(mpi.rank() == 0 ? total : 0));
  MPI_Gatherv(mine.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE,
              0, MPI_COMM_WORLD);
  std::string message;
  if (mpi.rank() == 0) {
    std::vector<RankSetup> ranks;
    for (std::size_t k = 0; k < lengths.size(); ++k)
      ranks.push_back(split(
          std::vector<char>(all.begin() + offsets[k], all.begin() + offsets[k] + lengths[k])));
    message = verdict(ranks);
  }
  int size = int(message.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, MPI_COMM_WORLD);
  message.resize(std::size_t(size));
  MPI_Bcast(message.data(), size, MPI_BYTE, 0, MPI_COMM_WORLD);
  return message;
}

void run_sweep_mpi(const MpiSession& mpi, const SweepCase& sweep_case, const SweepGrid& grid,
                   const std::vector<std::int64_t>& points, const SweepOptions& options,
                   const std::function<void(PointRecord)>& on_point,
                   const std::function<void(const SweepProgress&)>& progress) {
  if (mpi.size() == 1) {
    run_sweep(sweep_case, grid, points, options, on_point, progress);
    return;
  }
  if (mpi.rank() == 0)
    dispatch(mpi, points, on_point, progress);
  else
    work(sweep_case, grid);
}

}  // namespace quell::sweep
