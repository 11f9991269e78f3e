// The MPI backend of RunBatch (engine/batch.h, "Ranks"): rank 0 hands out chunks of indices as
// ranks ask for work and evaluates chunks itself between messages; at the end it broadcasts every
// slot, so every rank leaves the batch with the same results, as one process would.
//
// Messages (MPI_BYTE): a rank's results, kTagResult, [count][count × item] — each one also asks
// for the next chunk (count 0: the first asks); rank 0's answer, kTagAssign, [first][count] (count
// 0: no more work); after the batch one broadcast of every item. An item: [index][state][message]
// [codec bytes]. A worker keeps kQueued requests open, so while the queue is long it holds its
// next chunk as it works and never waits for rank 0; in the queue's tail rank 0 holds a busy
// worker's second request back, so the last chunks go to ranks that are free.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <chrono>
#include <cstring>
#include <future>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include "engine/batch_internal.h"
#include "engine/ranks.h"

#ifdef TUMBLEDOCK_HAVE_MPI
#include <mpi.h>
#endif

namespace tumbledock::engine::internal {
namespace {

/// Set on every rank while a distributed batch runs: a batch inside one of its evaluations runs
/// on its own rank (the others are busy with their own chunks).
std::atomic<bool> spreading{false};

}  // namespace

bool SpreadOverRanks(long n, const BatchOptions& options) {
  return WorldRanks().Distributed() && options.codec != nullptr && n > 1 && !spreading.load();
}

#ifndef TUMBLEDOCK_HAVE_MPI

std::vector<EvaluationStatus> DistributedBatch(long, const std::function<void(long)>&,
                                               const BatchOptions&) {
  throw std::logic_error("a distributed batch in a build without MPI");
}

#else

namespace {

constexpr int kTagResult = 11;
constexpr int kTagAssign = 12;
/// Requests a worker keeps open (measured on 2 cores, -np 2 against --threads 2, a 200-case
/// campaign: 0.84 of the threaded speed with 1, waiting for rank 0 between chunks).
constexpr int kQueued = 2;

/// Raw little buffers: the ranks are copies of one binary on one kind of machine.
class Writer {
 public:
  void Int(std::int64_t v) { Raw(&v, sizeof v); }
  void Text(const std::string& s) {
    Int(static_cast<std::int64_t>(s.size()));
    Raw(s.data(), s.size());
  }
  std::string& bytes() { return bytes_; }

 private:
  void Raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  std::int64_t Int() {
    std::int64_t v = 0;
    Need(sizeof v);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string Text() {
    const std::size_t n = static_cast<std::size_t>(Int());
    Need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }

 private:
  void Need(std::size_t n) const {
    if (at_ + n > bytes_.size()) throw std::logic_error("a truncated engine message");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

void WriteItem(long i, const EvaluationStatus& s, const BatchCodec& codec, Writer* w) {
  w->Int(i);
  w->Int(static_cast<std::int64_t>(s.state));
  w->Text(s.message);
  w->Text(s.Done() ? codec.save(i) : std::string());
}

/// Reads one item into its slot; returns its index.
long ReadItem(Reader* r, const BatchCodec& codec, std::vector<EvaluationStatus>* statuses) {
  const long i = static_cast<long>(r->Int());
  EvaluationStatus& s = (*statuses)[static_cast<std::size_t>(i)];
  s.state = static_cast<EvaluationStatus::State>(r->Int());
  s.message = r->Text();
  const std::string bytes = r->Text();
  if (s.Failed()) s.exception = std::make_exception_ptr(std::runtime_error(s.message));
  if (s.Done()) codec.load(i, bytes);
  return i;
}

void Send(const std::string& bytes, int to, int tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string Receive(int from, int tag, int* source) {
  MPI_Status st;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  int size = 0;
  MPI_Get_count(&st, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  MPI_Recv(bytes.data(), size, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (source != nullptr) *source = st.MPI_SOURCE;
  return bytes;
}

/// Every slot from rank 0 to the others, in pieces below MPI's int count.
void Broadcast(std::string* bytes) {
  std::int64_t size = static_cast<std::int64_t>(bytes->size());
  MPI_Bcast(&size, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  bytes->resize(static_cast<std::size_t>(size));
  constexpr std::int64_t kPiece = 1 << 30;
  for (std::int64_t at = 0; at < size; at += kPiece) {
    MPI_Bcast(bytes->data() + at, static_cast<int>(std::min(kPiece, size - at)), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  }
}

/// Calls the observer as batch.cpp does: serialised (one thread here), its first exception kept
/// and the batch cancelled.
struct Observer {
  const BatchOptions& options;
  std::exception_ptr error;
  void Finished(long i) {
    if (!options.on_finished || error) return;
    try {
      options.on_finished(i);
    } catch (...) {
      error = std::current_exception();
      if (options.cancel != nullptr) options.cancel->store(true);
    }
  }
};

bool Cancelled(const BatchOptions& o) { return o.cancel != nullptr && o.cancel->load(); }

/// Rank 0: the queue and its own chunks, then the broadcast. Its own chunk runs on a helper thread
/// while this thread answers the other ranks at once: a result larger than MPI's eager limit (a
/// few kB: four campaign records) blocks its sender until rank 0 posts the receive, so a rank 0
/// that answered only between its own evaluations kept its workers waiting (measured, 200-case
/// campaign, -np 2: the worker idle 1.7 s of 6.7 s).
std::vector<EvaluationStatus> Coordinate(long n, const std::function<void(long)>& evaluate,
                                         const BatchOptions& options) {
  const int size = WorldRanks().size;
  const int threads = std::max(1, options.threads);
  // A worker's chunk: a few rounds of its threads, small enough that the last chunks balance the
  // ranks (runs differ 10× in cost); rank 0 takes one round of its threads at a time.
  const long worker_chunk = std::clamp<long>(n / (4L * size), 1, 4L * threads);
  const long own_chunk = threads;
  std::vector<EvaluationStatus> statuses(static_cast<std::size_t>(n));
  Observer observer{options, nullptr};
  long next = 0;
  int working = size - 1;  // ranks that have not been told to stop
  std::vector<int> stops(static_cast<std::size_t>(size), 0);  // "no more work" answers sent
  const auto take = [&](long want, long* first) {
    *first = next;
    const long count = Cancelled(options) ? 0 : std::min(want, n - next);
    next += count;
    return count;
  };
  // Requests each worker has open (its first kQueued asks, then each of its results) and chunks
  // it holds. A chunk is handed out ahead of need only while the queue is long: in its tail a chunk
  // queued behind a running one waits there while other ranks idle (a 4-point boundary over two
  // ranks: efficiency 0.73 against two threads when every request was answered at once).
  std::vector<int> open(static_cast<std::size_t>(size), 0), held(static_cast<std::size_t>(size), 0);
  const auto ahead = [&] { return n - next >= 2L * size * worker_chunk; };
  const auto serve = [&](int source) {
    const std::size_t s = static_cast<std::size_t>(source);
    while (open[s] > 0 && (held[s] == 0 || ahead() || next == n || Cancelled(options))) {
      long first = 0;
      const long count = take(worker_chunk, &first);
      Writer w;
      w.Int(first);
      w.Int(count);
      Send(w.bytes(), source, kTagAssign);
      --open[s];
      if (count > 0) {
        ++held[s];
      } else if (++stops[s] == kQueued) {
        --working;  // every request it had open is answered "no more work"
      }
    }
  };
  // Requests held back are answered once their rank is free or the queue is empty.
  const auto serve_all = [&] {
    for (int source = 1; source < size; ++source) serve(source);
  };
  // One rank's results (each also a request): load them, observe them, answer.
  const auto answer = [&]() {
    int source = 0;
    const std::string message = Receive(MPI_ANY_SOURCE, kTagResult, &source);
    Reader r(message);
    const std::int64_t results = r.Int();
    for (std::int64_t k = results; k > 0; --k) {
      const long i = ReadItem(&r, *options.codec, &statuses);
      if (statuses[static_cast<std::size_t>(i)].state != EvaluationStatus::State::kSkipped) {
        observer.Finished(i);
      }
    }
    if (results > 0) --held[static_cast<std::size_t>(source)];
    ++open[static_cast<std::size_t>(source)];
    serve_all();
  };
  const auto pending = [] {
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    return flag != 0;
  };
  std::future<void> own;
  long own_first = 0, own_count = 0;
  for (;;) {
    while (pending()) answer();
    if (own.valid()) {
      if (own.wait_for(std::chrono::microseconds(200)) != std::future_status::ready) continue;
      own.get();
      for (long i = own_first; i < own_first + own_count; ++i) {
        if (statuses[static_cast<std::size_t>(i)].state != EvaluationStatus::State::kSkipped) {
          observer.Finished(i);
        }
      }
    }
    own_count = take(own_chunk, &own_first);
    serve_all();  // the queue may have just emptied
    if (own_count > 0) {
      own = std::async(std::launch::async, [&, first = own_first, count = own_count] {
        EvaluateRange(first, count, evaluate, threads, options.cancel, &statuses);
      });
      continue;
    }
    if (working == 0) break;
    answer();  // nothing left to evaluate here: wait for a rank
  }
  Writer all;
  all.Int(n);
  for (long i = 0; i < n; ++i) WriteItem(i, statuses[static_cast<std::size_t>(i)], *options.codec, &all);
  Broadcast(&all.bytes());
  if (observer.error) std::rethrow_exception(observer.error);
  return statuses;
}

/// Ranks above 0: ask, evaluate, send back, until told to stop; then every slot from rank 0.
std::vector<EvaluationStatus> Work(long n, const std::function<void(long)>& evaluate,
                                   const BatchOptions& options) {
  const int threads = std::max(1, options.threads);
  std::vector<EvaluationStatus> statuses(static_cast<std::size_t>(n));
  Writer ask;
  ask.Int(0);
  for (int k = 0; k < kQueued; ++k) Send(ask.bytes(), 0, kTagResult);
  for (;;) {
    const std::string message = Receive(0, kTagAssign, nullptr);
    Reader r(message);
    const long first = static_cast<long>(r.Int());
    const long count = static_cast<long>(r.Int());
    if (count == 0) {
      // Rank 0 has no more work: the other open requests are answered 0 too.
      for (int k = 1; k < kQueued; ++k) Receive(0, kTagAssign, nullptr);
      break;
    }
    EvaluateRange(first, count, evaluate, threads, nullptr, &statuses);
    Writer w;
    w.Int(count);
    for (long i = first; i < first + count; ++i) {
      WriteItem(i, statuses[static_cast<std::size_t>(i)], *options.codec, &w);
    }
    Send(w.bytes(), 0, kTagResult);
  }
  std::string all;
  Broadcast(&all);
  Reader r(all);
  Observer observer{options, nullptr};
  std::vector<long> finished;
  for (std::int64_t k = r.Int(); k > 0; --k) {
    const long i = ReadItem(&r, *options.codec, &statuses);
    if (statuses[static_cast<std::size_t>(i)].state != EvaluationStatus::State::kSkipped) {
      finished.push_back(i);
    }
  }
  // The same observer calls as rank 0 made (in index order: these ranks keep no completion order).
  for (long i : finished) observer.Finished(i);
  if (observer.error) std::rethrow_exception(observer.error);
  return statuses;
}

/// Clears `spreading` however the batch ends.
struct Spreading {
  Spreading() { spreading.store(true); }
  ~Spreading() { spreading.store(false); }
};

}  // namespace

std::vector<EvaluationStatus> DistributedBatch(long n, const std::function<void(long)>& evaluate,
                                               const BatchOptions& options) {
  const Spreading guard;
  return WorldRanks().Coordinator() ? Coordinate(n, evaluate, options)
                                    : Work(n, evaluate, options);
}

#endif

}  // namespace tumbledock::engine::internal
