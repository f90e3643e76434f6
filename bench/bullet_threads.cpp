// bench_bullet_threads: does Bullet's multithreaded world help with the Bullet we link?
// Part 1 reports what the linked Bullet offers for threading: the task schedulers it returns,
// BT_THREADSAFE as seen by the headers, whether btSetTaskScheduler + setNumThreads(2) sticks,
// and how many threads one btParallelFor actually runs on. Part 2 steps the same scene (a
// block of touching spheres on a static plane, all awake) in btDiscreteDynamicsWorld and in
// btDiscreteDynamicsWorldMt, interleaved (serial, mt, serial, mt, ...), and reports per-step
// wall time, the Mt/serial ratio and the CPU/wall ratio (above 1 only if threads ran).
// Internal units as packsim's: length 1 = one diameter (d = 5 mm), so gravity is -9.81/0.005.
#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcherMt.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolverMt.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorldMt.h>
#include <LinearMath/btThreads.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

namespace {

#define PACKSIM_STR2(x) #x
#define PACKSIM_STR(x) PACKSIM_STR2(x)

using Clock = std::chrono::steady_clock;

constexpr btScalar kRadius = 0.5;         // length unit = one diameter
constexpr btScalar kGravity = -9.81 / 0.005;  // m/s^2 over d = 5 mm
constexpr btScalar kDt = 0.001;           // 1 ms
constexpr int kIterations = 10;
constexpr int kThreads = 2;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// "Threads:" of /proc/self/status: the threads this process has right now.
int os_threads() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("Threads:", 0) == 0) return std::stoi(line.substr(8));
  return -1;
}

void describe(const char* what, btITaskScheduler* ts) {
  if (!ts) {
    std::printf("  %-32s null\n", what);
    return;
  }
  std::printf("  %-32s %p  name=\"%s\"  maxThreads=%d  numThreads=%d\n", what, static_cast<void*>(ts),
              ts->getName(), ts->getMaxNumThreads(), ts->getNumThreads());
}

// Records the OS threads a btParallelFor body runs on.
struct ThreadProbe : btIParallelForBody {
  mutable std::mutex m;
  mutable std::set<std::thread::id> ids;
  mutable int calls = 0;
  void forLoop(int begin, int end) const override {
    volatile double x = 0;  // a little work per index so a scheduler has a reason to split
    for (int i = begin; i < end; ++i)
      for (int k = 0; k < 20000; ++k) x = x + std::sqrt(double(i + k));
    std::lock_guard<std::mutex> g(m);
    ids.insert(std::this_thread::get_id());
    ++calls;
  }
};

// The scheduler the Mt world runs with: the first of default, OpenMP, TBB, PPL that exists,
// else the sequential one. Owned (btCreateDefaultTaskScheduler allocates; the others are
// process-wide singletons).
btITaskScheduler* g_default_ts = nullptr;

btITaskScheduler* report_schedulers() {
  std::printf("== What the linked Bullet offers (Bullet %d, btScalar %zu bytes)\n", btGetVersion(),
              sizeof(btScalar));
#ifdef BT_THREADSAFE
  std::printf("  BT_THREADSAFE in the headers    defined, value \"%s\"\n", PACKSIM_STR(BT_THREADSAFE));
#else
  std::printf("  BT_THREADSAFE in the headers    undefined (so #if BT_THREADSAFE is 0 here)\n");
#endif
  std::printf("  btIsMainThread()=%d  btThreadsAreRunning()=%d  btGetCurrentThreadIndex()=%u\n",
              int(btIsMainThread()), int(btThreadsAreRunning()), btGetCurrentThreadIndex());
  describe("btGetTaskScheduler() at start", btGetTaskScheduler());
  g_default_ts = btCreateDefaultTaskScheduler();
  describe("btCreateDefaultTaskScheduler()", g_default_ts);
  describe("btGetOpenMPTaskScheduler()", btGetOpenMPTaskScheduler());
  describe("btGetTBBTaskScheduler()", btGetTBBTaskScheduler());
  describe("btGetPPLTaskScheduler()", btGetPPLTaskScheduler());
  describe("btGetSequentialTaskScheduler()", btGetSequentialTaskScheduler());

  btITaskScheduler* best = g_default_ts;
  const char* from = "btCreateDefaultTaskScheduler()";
  if (!best) best = btGetOpenMPTaskScheduler(), from = "btGetOpenMPTaskScheduler()";
  if (!best) best = btGetTBBTaskScheduler(), from = "btGetTBBTaskScheduler()";
  if (!best) best = btGetPPLTaskScheduler(), from = "btGetPPLTaskScheduler()";
  if (!best) best = btGetSequentialTaskScheduler(), from = "btGetSequentialTaskScheduler()";
  std::printf("  best available                  %s\n", from);

  btSetTaskScheduler(best);
  best->setNumThreads(kThreads);
  btITaskScheduler* now = btGetTaskScheduler();
  std::printf("  after btSetTaskScheduler(best); best->setNumThreads(%d):\n", kThreads);
  std::printf("    btGetTaskScheduler() == best: %s;  getNumThreads() = %d  (asked for %d)\n",
              now == best ? "yes" : "no", now ? now->getNumThreads() : -1, kThreads);

  ThreadProbe probe;
  const double c0 = cpu_seconds();
  const auto w0 = Clock::now();
  btParallelFor(0, 256, 1, probe);
  const double wall = std::chrono::duration<double>(Clock::now() - w0).count();
  const double cpu = cpu_seconds() - c0;
  std::printf("  btParallelFor(0, 256, grain 1): %d body call(s) on %zu OS thread(s), cpu/wall %.2f\n",
              probe.calls, probe.ids.size(), wall > 0 ? cpu / wall : 0.0);
  std::printf("  OS threads in this process: %d\n\n", os_threads());
  return best;
}

// One world and everything it points at.
struct Scene {
  btDefaultCollisionConfiguration config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  btDbvtBroadphase broadphase;
  std::unique_ptr<btConstraintSolver> solver;     // serial solver, or the Mt large-island solver
  std::unique_ptr<btConstraintSolverPoolMt> pool;  // Mt only
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  btSphereShape sphere{kRadius};
  btStaticPlaneShape plane{btVector3(0, 0, 1), 0};
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  Scene(bool mt, int n) {
    if (mt) {
      dispatcher = std::make_unique<btCollisionDispatcherMt>(&config, 40);
      pool = std::make_unique<btConstraintSolverPoolMt>(kThreads);
      solver = std::make_unique<btSequentialImpulseConstraintSolverMt>();
      world = std::make_unique<btDiscreteDynamicsWorldMt>(dispatcher.get(), &broadphase, pool.get(),
                                                         solver.get(), &config);
    } else {
      dispatcher = std::make_unique<btCollisionDispatcher>(&config);
      solver = std::make_unique<btSequentialImpulseConstraintSolver>();
      world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), &broadphase, solver.get(), &config);
    }
    world->setGravity(btVector3(0, 0, kGravity));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = kIterations;
    info.m_splitImpulse = 1;
    world->setForceUpdateAllAabbs(false);  // as packsim

    auto add = [&](btCollisionShape* shape, btScalar mass, const btVector3& at) {
      btVector3 inertia(0, 0, 0);
      if (mass > 0) shape->calculateLocalInertia(mass, inertia);
      btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, shape, inertia);
      ci.m_startWorldTransform.setIdentity();
      ci.m_startWorldTransform.setOrigin(at);
      ci.m_friction = 0.5;
      ci.m_restitution = 0;
      auto b = std::make_unique<btRigidBody>(ci);
      if (mass > 0) b->setActivationState(DISABLE_DEACTIVATION);
      world->addRigidBody(b.get());
      bodies.push_back(std::move(b));
    };
    add(&plane, 0, btVector3(0, 0, 0));
    // Simple cubic block, spacing one diameter (touching), k x k per layer, bottom layer on
    // the plane; layers are filled until n spheres are placed.
    const int k = std::max(1, int(std::lround(std::cbrt(double(n)))));
    for (int i = 0; i < n; ++i) {
      const int x = i % k, y = (i / k) % k, z = i / (k * k);
      add(&sphere, 1, btVector3(btScalar(x), btScalar(y), kRadius + btScalar(z)));
    }
  }
  // Remove before the members (solver, dispatcher, shapes) go.
  ~Scene() {
    for (auto& b : bodies) world->removeRigidBody(b.get());
    world.reset();
  }
};

struct Timing {
  double wall_s = 0, cpu_s = 0;
  int os_threads = 0;
};

Timing run(bool mt, int n, int warmup, int steps) {
  Scene s(mt, n);
  for (int i = 0; i < warmup; ++i) s.world->stepSimulation(kDt, 0);
  const double c0 = cpu_seconds();
  const auto w0 = Clock::now();
  for (int i = 0; i < steps; ++i) s.world->stepSimulation(kDt, 0);
  Timing t;
  t.wall_s = std::chrono::duration<double>(Clock::now() - w0).count();
  t.cpu_s = cpu_seconds() - c0;
  t.os_threads = os_threads();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Bullet's task schedulers as linked, and btDiscreteDynamicsWorld vs btDiscreteDynamicsWorldMt "
      "(2 threads) on a resting block of N spheres, interleaved, minimum of --reps."};
  int steps = 120, warmup = 40, reps = 2;  // defaults: about 45 s here (bullet-threads.md)
  std::vector<int> sizes{200, 1000, 3000};
  app.add_option("--steps", steps, "timed steps per run")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--warmup", warmup, "untimed steps before timing")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--sizes", sizes, "numbers of spheres (space or comma separated)")->delimiter(',')->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--reps", reps, "repetitions of the serial, mt pair")->check(CLI::PositiveNumber)->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf("hardware_concurrency %u\n", std::thread::hardware_concurrency());
  btITaskScheduler* ts = report_schedulers();

  std::printf("== Stepping: spheres r=%.1f, simple cubic block on a plane, all awake, dt=%g, %d iterations,\n"
              "   split impulse, gravity %.0f; %d warm-up + %d timed steps per run; %d x (serial, mt)\n"
              "   interleaved, minimum of %d; mt = btDiscreteDynamicsWorldMt + btCollisionDispatcherMt +\n"
              "   btConstraintSolverPoolMt(%d) + btSequentialImpulseConstraintSolverMt, scheduler \"%s\" at %d\n\n",
              double(kRadius), double(kDt), kIterations, double(kGravity), warmup, steps, reps, reps, kThreads,
              ts->getName(), ts->getNumThreads());
  std::printf("%6s %8s %12s %12s %13s %9s %8s\n", "N", "variant", "us/step min", "us/step max", "ns/body-step",
              "cpu/wall", "threads");
  struct Row {
    int n;
    double serial_us, mt_us;
  };
  std::vector<Row> rows;
  for (int n : sizes) {
    Timing best[2], worst[2];
    for (int v = 0; v < 2; ++v) best[v].wall_s = 1e300, worst[v].wall_s = 0;
    for (int r = 0; r < reps; ++r)
      for (int v = 0; v < 2; ++v) {
        const Timing t = run(v == 1, n, warmup, steps);
        if (t.wall_s < best[v].wall_s) best[v] = t;
        if (t.wall_s > worst[v].wall_s) worst[v] = t;
      }
    for (int v = 0; v < 2; ++v) {
      const double us = 1e6 * best[v].wall_s / steps;
      std::printf("%6d %8s %12.1f %12.1f %13.1f %9.2f %8d\n", n, v ? "mt" : "serial", us,
                  1e6 * worst[v].wall_s / steps, 1e3 * us / n, best[v].cpu_s / best[v].wall_s, best[v].os_threads);
    }
    rows.push_back({n, 1e6 * best[0].wall_s / steps, 1e6 * best[1].wall_s / steps});
  }
  std::printf("\n%6s %12s %12s %10s\n", "N", "serial us", "mt us", "mt/serial");
  for (const Row& r : rows) std::printf("%6d %12.1f %12.1f %10.3f\n", r.n, r.serial_us, r.mt_us, r.mt_us / r.serial_us);

  btSetTaskScheduler(btGetSequentialTaskScheduler());
  delete g_default_ts;
  return 0;
}
