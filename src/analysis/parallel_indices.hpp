#pragma once
// Independent pieces of one analysis (the 2n stride returns of a finite-difference Jacobian, the
// samples of a fraction estimate) on a few threads of this process. Each index writes its own slot,
// so what the caller assembles is the same bits for any number of threads.

#include <functional>

namespace pdw {

/// Calls f(i) once for every i in [0, count), on min(threads, count) threads (threads >= 1; one: on
/// the calling thread). The first exception a call throws is rethrown here once all threads have
/// stopped; the calls not yet started are then skipped.
void ForEachIndex(int count, int threads, const std::function<void(int index)>& f);

}  // namespace pdw
