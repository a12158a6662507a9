#pragma once
// RAII owners for ODE's C resources, ODE's process and thread set-up, and the contact model that the
// walker and the physics tests share.
//
// Thread safety: ODE is initialised once per process (dInitODE2) and each thread that simulates calls
// dAllocateODEDataForThread before touching ODE; OdeThreadScope does both. pdw never uses ODE's
// spaces or dWorldQuickStep: collisions are dCollide of each geom against the plane (pure functions
// for these primitives), and dWorldStep has no random constraint reordering, so one world's result
// never depends on what other threads do.

#include <ode/ode.h>

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pdw {

/// Call at the start of any function that creates ODE objects on the current thread. Cheap after
/// the first call on a thread.
void EnsureOdeForThisThread();

/// Number of ODE messages (warnings) raised on this thread since it started. A run compares the
/// count before and after; the test fixture fails on any.
int OdeMessageCount();
/// Number of ODE messages raised on every thread of the process since it started (worker threads
/// included): what the test fixture checks.
long long OdeMessageCountAllThreads();

struct GeomDeleter { void operator()(dxGeom* g) const { dGeomDestroy(g); } };
struct JointGroupDeleter { void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); } };
struct ThreadingDeleter {
  void operator()(dxThreadingImplementation* t) const { dThreadingFreeImplementation(t); }
};
using GeomPtr = std::unique_ptr<dxGeom, GeomDeleter>;
using JointGroupPtr = std::unique_ptr<dxJointGroup, JointGroupDeleter>;
using ThreadingPtr = std::unique_ptr<dxThreadingImplementation, ThreadingDeleter>;

/// A world that owns its stepping "threading implementation". NOTE: ODE's default one is a single
/// process-wide object whose fake wait/wakeup asserts when two threads step worlds at once; each
/// world gets its own self-threaded one instead. Destroys the world before the implementation.
class OdeWorld {
 public:
  OdeWorld();
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;
  dWorldID get() const { return world_; }

 private:
  ThreadingPtr threading_;
  dWorldID world_ = nullptr;
};

/// The soft, frictional contact every pdw body makes with the incline.
struct ContactModel {
  double friction = 1.0;        ///< Coulomb coefficient (dContactApprox1: a finite pyramid)
  double stiffness = 2.0e5;     ///< (unit: N m^-1)
  double damping = 1.0e3;       ///< (unit: N s m^-1)
  double time_step = 0.001;     ///< (unit: s)
};

/// ERP and CFM that make a constraint an implicit spring-damper of stiffness k and damping c over a
/// step h: ERP = hk/(hk+c), CFM = 1/(hk+c). Returns {0, 0} when hk + c == 0 (no spring at all).
struct SoftConstraint { double erp, cfm; };
SoftConstraint ImplicitSpring(double stiffness, double damping, double time_step);

/// The ODE surface parameters of ContactModel.
dSurfaceParameters MakeSurface(const ContactModel& model);

// Conversions between Eigen and ODE.
inline Eigen::Vector3d ToEigen(const dReal* v) { return {v[0], v[1], v[2]}; }
/// ODE's dMatrix3 is 3x4, row-major, the 4th column unused.
void ToOde(const Eigen::Matrix3d& r, dMatrix3 out);
/// An ODE dMatrix3 (3x4, row-major, 4th column unused: rotations, a dMass inertia) as an Eigen matrix.
Eigen::Matrix3d Matrix3FromOde(const dReal* m);
Eigen::Matrix3d RotationOf(dBodyID body);
Eigen::Quaterniond QuaternionOf(dBodyID body);

}  // namespace pdw
