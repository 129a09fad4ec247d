// The lock of the Fortran routines that are not reentrant (docs/architecture.md, "Threads"):
// Debian's libslicot 5.0 keeps SAVE'd variables in IB01AD, IB01MD, IB01MY (the sample count and
// workspace of IB01AD's sequential batches, carried from one call to the next), MB01PD (a lazy
// initialization of machine constants: FIRST, BIGNUM, SMLNUM) and MB02PD (RPVGRW), and
// OpenBLAS's LAPACK keeps DLACON's reverse-communication state in static storage (`nm` of
// libslicot.a and liblapack: these are the only local static symbols; Debian builds the rest
// with its locals on the stack). Private to the linalg module.
#pragma once

#include <mutex>

namespace quell::fortran {

// Held around every call of a SLICOT routine whose call graph (`nm -u`, transitively) reaches
// one of them: IB01AD (the whole sequence of batches of one identification), IB01BD, SB10FD,
// SB10DD, SB10ED, SB10HD (MB02PD, DLACON), TB01PD, AB09ID, SB10YD (MB01PD). One lock for all,
// because they share MB01PD, MB02PD and DLACON; a wrapper holds it only around its routine, never
// while calling another wrapper.
[[nodiscard]] std::unique_lock<std::mutex> lock_static_state();

}  // namespace quell::fortran
