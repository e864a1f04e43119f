#include "src/sweep/mpi_backend.h"

#include <mpi.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "src/io/interrupt.h"
#include "src/sim/error.h"

namespace pg::sweep {
namespace {

constexpr int kTagRequest = 1;  // worker -> master: kReady, kRan, kStopped
constexpr int kTagAssign = 2;   // master -> worker: text length, -1 stop
constexpr int kTagRun = 3;      // master -> worker: the run as JSON text
constexpr int kReady = 0;
constexpr int kRan = 1;
constexpr int kStopped = 2;  // the worker was interrupted

void Broadcast(std::string* text, int rank) {
  long long n = rank == 0 ? static_cast<long long>(text->size()) : 0;
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (n < 0) return;
  text->resize(static_cast<size_t>(n));
  MPI_Bcast(text->data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

// Rank 0's side: workers that asked for work and got none wait in idle_
// until the next batch or the end.
class RankPool {
 public:
  RankPool(int size, std::string dir)
      : unseen_(size - 1), dir_(std::move(dir)) {}

  bool Run(const Plan& plan, const std::vector<int>& indices,
           const OnPointDone& done) {
    size_t next = 0;
    std::map<int, int> busy;  // rank -> plan index
    auto serve = [&](int rank) {
      RunRecord rec;  // points finished earlier (a resumed sweep) are skipped
      while (next < indices.size() &&
             ReadFinished(Folder(plan.runs[indices[next]]), &rec)) {
        ++next;
      }
      if (stopped_ || Interrupted() || next >= indices.size()) {
        idle_.push_back(rank);
        return;
      }
      const PlannedRun& r = plan.runs[indices[next]];
      const std::string text = nlohmann::json{
          {"folder", r.folder},
          {"args", r.args},
          {"index", r.point.index}}.dump();
      long long n = static_cast<long long>(text.size());
      MPI_Send(&n, 1, MPI_LONG_LONG, rank, kTagAssign, MPI_COMM_WORLD);
      MPI_Send(text.data(), static_cast<int>(n), MPI_CHAR, rank, kTagRun,
               MPI_COMM_WORLD);
      busy[rank] = indices[next++];
    };
    std::vector<int> waiting;
    waiting.swap(idle_);
    for (const int rank : waiting) serve(rank);
    while (!busy.empty() || (unseen_ > 0 && next < indices.size() &&
                             !stopped_ && !Interrupted())) {
      int msg = kReady;
      MPI_Status st;
      MPI_Recv(&msg, 1, MPI_INT, MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD,
               &st);
      const auto it = busy.find(st.MPI_SOURCE);
      if (it == busy.end()) {
        --unseen_;
      } else {
        RunRecord rec;
        const PlannedRun& run = plan.runs[it->second];
        if (msg == kRan && done && ReadFinished(Folder(run), &rec)) {
          done(run, rec);
        }
        busy.erase(it);
      }
      if (msg == kStopped) stopped_ = true;
      serve(st.MPI_SOURCE);
    }
    return !stopped_ && !Interrupted() && next == indices.size();
  }

  // Tells every worker to stop (those not yet heard from when they ask).
  void Stop() {
    long long stop = -1;
    for (const int rank : idle_) {
      MPI_Send(&stop, 1, MPI_LONG_LONG, rank, kTagAssign, MPI_COMM_WORLD);
    }
    idle_.clear();
    for (; unseen_ > 0; --unseen_) {
      int msg = kReady;
      MPI_Status st;
      MPI_Recv(&msg, 1, MPI_INT, MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD,
               &st);
      MPI_Send(&stop, 1, MPI_LONG_LONG, st.MPI_SOURCE, kTagAssign,
               MPI_COMM_WORLD);
    }
  }

 private:
  std::string Folder(const PlannedRun& r) const {
    return (std::filesystem::path(dir_) / r.folder).string();
  }

  int unseen_;
  bool stopped_ = false;
  std::vector<int> idle_;
  std::string dir_;
};

// Ranks 1..K-1: run what rank 0 sends until told to stop.
void Worker(const Plan& plan, const std::string& dir) {
  int msg = kReady;
  for (;;) {
    MPI_Send(&msg, 1, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
    long long n = -1;
    MPI_Recv(&n, 1, MPI_LONG_LONG, 0, kTagAssign, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (n < 0) return;
    std::string text(static_cast<size_t>(n), '\0');
    MPI_Recv(text.data(), static_cast<int>(n), MPI_CHAR, 0, kTagRun,
             MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const nlohmann::json j = nlohmann::json::parse(text);
    PlannedRun run;
    run.folder = j.at("folder");
    run.args = j.at("args").get<std::vector<std::string>>();
    run.point.index = j.at("index");
    RunRecord rec;
    msg = RunPoint(plan, run, dir, &rec) ? kRan : kStopped;
  }
}

// Rank 0: the plan's text for the other ranks ("" and exit 2 on a bad spec).
std::unique_ptr<Plan> PlanOnRankZero(const MpiSweep& s, int* code) {
  std::unique_ptr<Plan> plan;
  std::string text;
  try {
    plan = std::make_unique<Plan>(s.plan());
    text = PlanToJson(*plan).dump();
  } catch (const Error& e) {
    std::cerr << "sweep: error: " << e.what() << "\n";
    *code = 2;
  }
  if (*code != 0) {
    long long fail = -1;  // tells the other ranks to stop
    MPI_Bcast(&fail, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    plan.reset();
  } else {
    Broadcast(&text, 0);
  }
  return plan;
}

std::unique_ptr<Plan> PlanOnWorker(const MpiSweep& s, int* code) {
  long long n = 0;
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (n < 0) {
    *code = 2;
    return nullptr;
  }
  std::string text(static_cast<size_t>(n), '\0');
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return std::make_unique<Plan>(s.plan_from_json(nlohmann::json::parse(text)));
}

int Drive(const Plan& plan, const MpiSweep& s, int size) {
  RankPool pool(size, s.dir);
  int code = 2;
  try {
    code = size == 1
               ? s.drive(plan, LocalBatch(s.dir, s.local_workers))
               : s.drive(plan, [&](const Plan& p, const std::vector<int>& in,
                                   const OnPointDone& done) {
                   return pool.Run(p, in, done);
                 });
  } catch (const Error& e) {
    std::cerr << "sweep: error: " << e.what() << "\n";
  }
  if (size > 1) pool.Stop();
  return code;
}

}  // namespace

bool StartedByMpirun() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size != nullptr;
}

int RunMpiSweep(int* argc, char*** argv, const MpiSweep& s) {
  MPI_Init(argc, argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  InstallInterruptHandler();
  int code = 0;
  std::unique_ptr<Plan> plan =
      rank == 0 ? PlanOnRankZero(s, &code) : PlanOnWorker(s, &code);
  if (code == 0) {
    if (rank == 0) {
      code = Drive(*plan, s, size);
    } else {
      Worker(*plan, s.dir);
    }
  }
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return code;
}

}  // namespace pg::sweep
