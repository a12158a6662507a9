#pragma once
// The byte codecs of the gait analysis's trials (evo/trial_batch.hpp): a trial's context and its
// outcome cross to another thread or MPI rank as bytes, so every result a trial returns (a push's
// bisection, a half of the slope sweep: fixed points, multipliers, continuations) has a writer and
// a reader here. Raw bytes: every rank runs the same binary. Used by walker_analysis.cpp only.

#include <complex>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "analysis/continuation.hpp"
#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/robustness.hpp"
#include "core/config.hpp"
#include "core/genome.hpp"
#include "walker_analysis/walker_analysis.hpp"

namespace pdw::trial_codec {

/// Appends and reads the context's fields as raw bytes (every rank runs the same binary).
struct ContextWriter {
  std::string bytes;
  template <class T>
  void Put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void PutString(const std::string& s) {
    Put(static_cast<std::uint64_t>(s.size()));
    bytes += s;
  }
  void PutVector(const Eigen::VectorXd& x) {
    Put(static_cast<std::uint64_t>(x.size()));
    bytes.append(reinterpret_cast<const char*>(x.data()), sizeof(double) * static_cast<std::size_t>(x.size()));
  }
  void PutMatrix(const Eigen::MatrixXd& m) {
    Put(static_cast<std::uint64_t>(m.rows()));
    Put(static_cast<std::uint64_t>(m.cols()));
    bytes.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * static_cast<std::size_t>(m.size()));
  }
  template <class T>
  void PutList(const std::vector<T>& v) {
    Put(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) Put(x);
  }
  void PutStates(const std::vector<Eigen::VectorXd>& v) {
    Put(static_cast<std::uint64_t>(v.size()));
    for (const Eigen::VectorXd& x : v) PutVector(x);
  }
};

struct ContextReader {
  const std::string& bytes;
  std::size_t at = 0;
  template <class T>
  T Get() {
    if (at + sizeof(T) > bytes.size()) throw std::invalid_argument("robustness trial context is cut short");
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string GetString() {
    const auto n = Get<std::uint64_t>();
    if (at + n > bytes.size()) throw std::invalid_argument("robustness trial context is cut short");
    std::string s = bytes.substr(at, n);
    at += n;
    return s;
  }
  Eigen::VectorXd GetVector() {
    Eigen::VectorXd x(static_cast<Eigen::Index>(Get<std::uint64_t>()));
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = Get<double>();
    return x;
  }
  Eigen::MatrixXd GetMatrix() {
    const auto rows = static_cast<Eigen::Index>(Get<std::uint64_t>());
    Eigen::MatrixXd m(rows, static_cast<Eigen::Index>(Get<std::uint64_t>()));
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = Get<double>();
    return m;
  }
  template <class T>
  std::vector<T> GetList() {
    std::vector<T> v(Get<std::uint64_t>());
    for (T& x : v) x = Get<T>();
    return v;
  }
  std::vector<Eigen::VectorXd> GetStates() {
    std::vector<Eigen::VectorXd> v(Get<std::uint64_t>());
    for (Eigen::VectorXd& x : v) x = GetVector();
    return v;
  }
};

/// A push's bisection as bytes, and back (ReadPush throws std::invalid_argument on short input).
std::string PushOutcome(const BisectionResult& b);
BisectionResult ReadPush(const std::string& bytes);

/// A fixed point (with its Jacobian and orbit) and Floquet multipliers, appended and read back.
void PutFixedPoint(ContextWriter& w, const FixedPoint& f);
FixedPoint GetFixedPoint(ContextReader& r);
void PutFloquet(ContextWriter& w, const Floquet& f);
Floquet GetFloquet(ContextReader& r);

/// A continuation (its points and bifurcations) as bytes, and back: the outcome of a sweep half.
/// DecodeContinuation throws std::invalid_argument on bytes it did not write.
std::string EncodeContinuation(const Continuation& c);
Continuation DecodeContinuation(const std::string& bytes);

/// The robustness trials' context: the body, its world, the orbit, and the estimators' options
/// (only the fields EncodeRobustnessContext writes: base, seed, and the estimators').
struct RobustnessContext {
  Genome genome;
  Config config;
  WalkerAnalysisOptions options;
  std::vector<Eigen::VectorXd> orbit;
};
std::string EncodeRobustnessContext(const RobustnessContext& c);
/// Throws std::invalid_argument on bytes it did not write (and InputError on a config it cannot read).
RobustnessContext DecodeRobustnessContext(const std::string& bytes);

/// The slope sweep's context: the body, its world, the base touchdown, the continuation's options
/// and the two halves' slopes (down, descending; up, ascending).
struct SweepContext {
  Genome genome;
  Config config;
  int base = -2;
  ContinuationOptions options;         ///< options.newton.period: the branch's period
  /// The swept gene; Gene::kCount: the slope, in rad (a gene's values are in its Table I unit).
  Gene gene = Gene::kCount;
  std::vector<double> halves[2];
  Eigen::VectorXd guess;               ///< where both halves start, at the body's own value
};
std::string EncodeSweepContext(const SweepContext& c);
/// Throws as DecodeRobustnessContext.
SweepContext DecodeSweepContext(const std::string& bytes);

}  // namespace pdw::trial_codec
