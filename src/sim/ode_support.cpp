#include "sim/ode_support.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <mutex>

namespace pdw {
namespace {

thread_local int t_message_count = 0;
std::atomic<long long> g_message_count{0};

void OnMessage(int num, const char* msg, va_list ap) {
  ++t_message_count;
  g_message_count.fetch_add(1, std::memory_order_relaxed);
  std::fprintf(stderr, "ODE message %d: ", num);
  std::vfprintf(stderr, msg, ap);
  std::fprintf(stderr, "\n");
}

[[noreturn]] void OnFatal(int num, const char* msg, va_list ap) {
  // An ODE error or internal assertion is a bug in how pdw drives the engine: stop loudly.
  std::fprintf(stderr, "ODE fatal %d: ", num);
  std::vfprintf(stderr, msg, ap);
  std::fprintf(stderr, "\n");
  std::abort();
}

struct OdeProcess {
  OdeProcess() {
    dSetMessageHandler(&OnMessage);
    dSetErrorHandler(&OnFatal);
    dSetDebugHandler(&OnFatal);
    dInitODE2(0);
  }
  // NOTE: no dCloseODE() at exit: worker threads may still hold per-thread data while statics are
  // destroyed, and the OS reclaims everything anyway.
};

struct OdeThread {
  OdeThread() { dAllocateODEDataForThread(dAllocateMaskAll); }
};

}  // namespace

void EnsureOdeForThisThread() {
  static OdeProcess process;
  thread_local OdeThread thread;
  (void)process;
  (void)thread;
}

int OdeMessageCount() { return t_message_count; }
long long OdeMessageCountAllThreads() { return g_message_count.load(std::memory_order_relaxed); }

OdeWorld::OdeWorld() {
  EnsureOdeForThisThread();
  threading_.reset(dThreadingAllocateSelfThreadedImplementation());
  world_ = dWorldCreate();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_.get()),
                                       threading_.get());
}

OdeWorld::~OdeWorld() {
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
}

SoftConstraint ImplicitSpring(double k, double c, double h) {
  const double denom = h * k + c;
  if (denom <= 0.0) return {0.0, 0.0};
  return {h * k / denom, 1.0 / denom};
}

dSurfaceParameters MakeSurface(const ContactModel& m) {
  dSurfaceParameters s{};
  // NOTE: dContactApprox1 with a finite mu; with dInfinity the trailing foot can stay pinned.
  s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  s.mu = m.friction;
  const SoftConstraint soft = ImplicitSpring(m.stiffness, m.damping, m.time_step);
  s.soft_erp = soft.erp;
  s.soft_cfm = soft.cfm;
  return s;
}

void ToOde(const Eigen::Matrix3d& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
    out[4 * i + 3] = 0.0;
  }
}

Eigen::Matrix3d Matrix3FromOde(const dReal* m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[4 * i + j];
  return r;
}

Eigen::Matrix3d RotationOf(dBodyID body) { return Matrix3FromOde(dBodyGetRotation(body)); }

Eigen::Quaterniond QuaternionOf(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

}  // namespace pdw
