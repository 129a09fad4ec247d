// The one place where quell declares the Fortran (SLICOT, LAPACK) routines it calls, and the
// check that turns their failures into C++ exceptions. Private to the linalg module: the rest of
// quell calls the C++ functions of include/quell/linalg/ instead.
//
// Conventions (gfortran): every argument by pointer, column-major arrays, LOGICAL as int, and one
// hidden trailing length argument (size_t) per CHARACTER argument, in order.
#pragma once

#include <complex>
#include <cstddef>
#include <string>

namespace quell::fortran {

using fint = int;
using flogical = int;
using fchar_len = std::size_t;
using fcomplex = std::complex<double>;

// Called after every Fortran routine: throws InvalidArgument if XERBLA was called during it (an
// argument error, naming the routine and argument), and otherwise returns `info` for the caller
// to interpret. Call clear_argument_error() before the routine.
void clear_argument_error();
int check_argument_error(const char* routine, fint info);

}  // namespace quell::fortran

extern "C" {

// XERBLA is overridden by quell (xerbla.cpp): it records the error instead of stopping.
void xerbla_(const char* srname, const quell::fortran::fint* info,
             quell::fortran::fchar_len srname_len);

// DGEBAL (LAPACK): balancing of a general matrix by permutation and/or diagonal scaling
// (Parlett & Reinsch 1969).
void dgebal_(const char* job, const quell::fortran::fint* n, double* a,
             const quell::fortran::fint* lda, quell::fortran::fint* ilo, quell::fortran::fint* ihi,
             double* scale, quell::fortran::fint* info, quell::fortran::fchar_len);

// TB01KD (SLICOT): additive spectral decomposition: U⁻¹AU = blkdiag(A11, A22) with the NDIM
// eigenvalues of A11 in the domain (continuous, STDOM 'S': Re λ < ALPHA), B ← U⁻¹B, C ← CU.
// JOBA 'G': general A; LDWORK ≥ 3N. INFO 1: QR failed, 2: reordering failed, 3: the blocks
// could not be separated (eigenvalues too close).
void tb01kd_(const char* dico, const char* stdom, const char* joba, const quell::fortran::fint* n,
             const quell::fortran::fint* m, const quell::fortran::fint* p, const double* alpha,
             double* a, const quell::fortran::fint* lda, double* b, const quell::fortran::fint* ldb,
             double* c, const quell::fortran::fint* ldc, quell::fortran::fint* ndim, double* u,
             const quell::fortran::fint* ldu, double* wr, double* wi, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len);

// DGESDD (LAPACK): singular value decomposition by divide and conquer, A = U Σ Vᵀ; JOBZ 'S' thin
// U and Vᵀ, 'N' values only. LWORK = −1 is a workspace query; IWORK has 8·min(M, N) entries.
void dgesdd_(const char* jobz, const quell::fortran::fint* m, const quell::fortran::fint* n,
             double* a, const quell::fortran::fint* lda, double* s, double* u,
             const quell::fortran::fint* ldu, double* vt, const quell::fortran::fint* ldvt,
             double* work, const quell::fortran::fint* lwork, quell::fortran::fint* iwork,
             quell::fortran::fint* info, quell::fortran::fchar_len);

// DPOTRF (LAPACK): Cholesky factorization, blocked; UPLO 'L' gives A = L Lᵀ in the lower triangle.
// INFO > 0: the leading minor of that order is not positive definite.
void dpotrf_(const char* uplo, const quell::fortran::fint* n, double* a,
             const quell::fortran::fint* lda, quell::fortran::fint* info,
             quell::fortran::fchar_len);

// DTRMM (BLAS 3): B := alpha op(A) B (SIDE 'L') with A triangular.
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag,
            const quell::fortran::fint* m, const quell::fortran::fint* n, const double* alpha,
            const double* a, const quell::fortran::fint* lda, double* b,
            const quell::fortran::fint* ldb, quell::fortran::fchar_len, quell::fortran::fchar_len,
            quell::fortran::fchar_len, quell::fortran::fchar_len);

// DSYMV (BLAS 2): y := alpha A x + beta y with A symmetric, only the UPLO triangle read.
void dsymv_(const char* uplo, const quell::fortran::fint* n, const double* alpha, const double* a,
            const quell::fortran::fint* lda, const double* x, const quell::fortran::fint* incx,
            const double* beta, double* y, const quell::fortran::fint* incy,
            quell::fortran::fchar_len);

// DSYMM (BLAS 3): C := alpha A B + beta C (SIDE 'L') with A symmetric, only the UPLO triangle read.
void dsymm_(const char* side, const char* uplo, const quell::fortran::fint* m,
            const quell::fortran::fint* n, const double* alpha, const double* a,
            const quell::fortran::fint* lda, const double* b, const quell::fortran::fint* ldb,
            const double* beta, double* c, const quell::fortran::fint* ldc,
            quell::fortran::fchar_len, quell::fortran::fchar_len);

// DGEBRD (LAPACK): bidiagonal reduction A = Q B Pᵀ (B upper bidiagonal for M ≥ N), Q and P as
// Householder reflectors in A, TAUQ, TAUP. LWORK = −1 is a workspace query.
void dgebrd_(const quell::fortran::fint* m, const quell::fortran::fint* n, double* a,
             const quell::fortran::fint* lda, double* d, double* e, double* tauq, double* taup,
             double* work, const quell::fortran::fint* lwork, quell::fortran::fint* info);

// DBDSQR (LAPACK): singular values (and optionally vectors) of a bidiagonal matrix by implicit
// zero-shift QR, to high relative accuracy; NCVT = NRU = NCC = 0 for values only, WORK 4·N.
void dbdsqr_(const char* uplo, const quell::fortran::fint* n, const quell::fortran::fint* ncvt,
             const quell::fortran::fint* nru, const quell::fortran::fint* ncc, double* d, double* e,
             double* vt, const quell::fortran::fint* ldvt, double* u,
             const quell::fortran::fint* ldu, double* c, const quell::fortran::fint* ldc,
             double* work, quell::fortran::fint* info, quell::fortran::fchar_len);

// DBDSVDX (LAPACK): selected singular triplets of an N×N bidiagonal matrix (RANGE 'I': the IL-th
// to IU-th largest); Z (LDZ ≥ 2N) holds U in rows 1..N and V in rows N+1..2N; WORK 14·N,
// IWORK 12·N.
void dbdsvdx_(const char* uplo, const char* jobz, const char* range, const quell::fortran::fint* n,
              const double* d, const double* e, const double* vl, const double* vu,
              const quell::fortran::fint* il, const quell::fortran::fint* iu,
              quell::fortran::fint* ns, double* s, double* z, const quell::fortran::fint* ldz,
              double* work, quell::fortran::fint* iwork, quell::fortran::fint* info,
              quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len);

// DORMBR (LAPACK): C := Q C or P C (SIDE 'L', TRANS 'N') with the reflectors of DGEBRD (VECT 'Q'
// or 'P'); K is the number of columns (Q) or rows (P) of the reduced matrix. LWORK = −1 queries.
void dormbr_(const char* vect, const char* side, const char* trans, const quell::fortran::fint* m,
             const quell::fortran::fint* n, const quell::fortran::fint* k, const double* a,
             const quell::fortran::fint* lda, const double* tau, double* c,
             const quell::fortran::fint* ldc, double* work, const quell::fortran::fint* lwork,
             quell::fortran::fint* info, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len);

// SB03MD: continuous or discrete Lyapunov equation, Bartels–Stewart via the real Schur form.
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana,
             const quell::fortran::fint* n, double* a, const quell::fortran::fint* lda, double* u,
             const quell::fortran::fint* ldu, double* c, const quell::fortran::fint* ldc,
             double* scale, double* sep, double* ferr, double* wr, double* wi,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fint* info, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// SB03OD: Cholesky factor of the solution of a stable Lyapunov equation (Hammarling).
void sb03od_(const char* dico, const char* fact, const char* trans, const quell::fortran::fint* n,
             const quell::fortran::fint* m, double* a, const quell::fortran::fint* lda, double* q,
             const quell::fortran::fint* ldq, double* b, const quell::fortran::fint* ldb,
             double* scale, double* wr, double* wi, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len);

// SB02OD: continuous or discrete algebraic Riccati equation, generalized Schur method on the
// extended Hamiltonian / symplectic pencil. Q, R and L are modified internally and restored on
// exit, hence not const.
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
             const char* jobl, const char* sort, const quell::fortran::fint* n,
             const quell::fortran::fint* m, const quell::fortran::fint* p, const double* a,
             const quell::fortran::fint* lda, const double* b, const quell::fortran::fint* ldb,
             double* q, const quell::fortran::fint* ldq, double* r, const quell::fortran::fint* ldr,
             double* l, const quell::fortran::fint* ldl, double* rcond, double* x,
             const quell::fortran::fint* ldx, double* alfar, double* alfai, double* beta, double* s,
             const quell::fortran::fint* lds, double* t, const quell::fortran::fint* ldt, double* u,
             const quell::fortran::fint* ldu, const double* tol, quell::fortran::fint* iwork,
             double* dwork, const quell::fortran::fint* ldwork, quell::fortran::flogical* bwork,
             quell::fortran::fint* info, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len);

// DGEEV (LAPACK): eigenvalues (and optionally eigenvectors) of a general matrix: balancing,
// Hessenberg reduction, Francis QR (DHSEQR). A is overwritten. JOBVL = JOBVR = 'N': values only,
// LWORK ≥ 3N; LWORK = −1 is a workspace query. INFO > 0: the QR algorithm failed to converge.
void dgeev_(const char* jobvl, const char* jobvr, const quell::fortran::fint* n, double* a,
            const quell::fortran::fint* lda, double* wr, double* wi, double* vl,
            const quell::fortran::fint* ldvl, double* vr, const quell::fortran::fint* ldvr,
            double* work, const quell::fortran::fint* lwork, quell::fortran::fint* info,
            quell::fortran::fchar_len, quell::fortran::fchar_len);

// DLANV2 (LAPACK): the Schur factorization of a real 2×2 matrix in standardized form, and its
// eigenvalues (rt1r, rt1i), (rt2r, rt2i) — the last step of DHSEQR, so DGEEV's values for a block.
void dlanv2_(double* a, double* b, double* c, double* d, double* rt1r, double* rt1i, double* rt2r,
             double* rt2i, double* cs, double* sn);

// MB03XD (SLICOT): eigenvalues of the Hamiltonian matrix [A G; Q −Aᵀ] (G = Gᵀ, Q = Qᵀ) by the
// symplectic URV and periodic Schur decompositions (Benner, Mehrmann & Xu 1998): backward stable,
// the eigenvalues in exact (λ, −λ) pairs. QG (N×(N+1)): Q's lower triangle in columns 1..N, G's
// upper triangle in columns 2..N+1. JOB 'E', JOBU 'N', JOBV 'N': values only, the N with
// Im λ ≥ 0 (real ones: the positive) in WR, WI; T N×N workspace; LDWORK ≥ max(2, 7N + N²).
// DWORK(2) returns the 1-norm of the (balanced) Hamiltonian. INFO > 0: periodic QR failed.
void mb03xd_(const char* balanc, const char* job, const char* jobu, const char* jobv,
             const quell::fortran::fint* n, double* a, const quell::fortran::fint* lda, double* qg,
             const quell::fortran::fint* ldqg, double* t, const quell::fortran::fint* ldt,
             double* u1, const quell::fortran::fint* ldu1, double* u2,
             const quell::fortran::fint* ldu2, double* v1, const quell::fortran::fint* ldv1,
             double* v2, const quell::fortran::fint* ldv2, double* wr, double* wi,
             quell::fortran::fint* ilo, double* scale, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len);

// AB13DD: L-infinity norm of a continuous or discrete descriptor system (Bruinsma–Steinbuch).
// A, E, B, C, D are inputs only (the routine works on copies in DWORK).
void ab13dd_(const char* dico, const char* jobe, const char* equil, const char* jobd,
             const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* p, double* fpeak, const double* a,
             const quell::fortran::fint* lda, const double* e, const quell::fortran::fint* lde,
             const double* b, const quell::fortran::fint* ldb, const double* c,
             const quell::fortran::fint* ldc, const double* d, const quell::fortran::fint* ldd,
             double* gpeak, const double* tol, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fcomplex* cwork,
             const quell::fortran::fint* lcwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len);

// TB05AD: frequency response C (freq·I − A)⁻¹ B, after a one-time Hessenberg reduction of A.
// With INITA = 'G', A, B, C are overwritten by the reduced H, Qᵀ B, C Q; with INITA = 'H' they
// are only read.
void tb05ad_(const char* baleig, const char* inita, const quell::fortran::fint* n,
             const quell::fortran::fint* m, const quell::fortran::fint* p,
             const quell::fortran::fcomplex* freq, double* a, const quell::fortran::fint* lda,
             double* b, const quell::fortran::fint* ldb, double* c, const quell::fortran::fint* ldc,
             double* rcond, quell::fortran::fcomplex* g, const quell::fortran::fint* ldg,
             double* evre, double* evim, quell::fortran::fcomplex* hinvb,
             const quell::fortran::fint* ldhinv, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fcomplex* zwork,
             const quell::fortran::fint* lzwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// SB10FD: H-infinity (sub)optimal controller for a given gamma (Glover & Doyle 1988 formulas,
// after the D12/D21 normalization of SB10PD). A, B, C, D are inputs only (copied internally).
// Called from the control module (src/control/hinfsyn.cpp).
void sb10fd_(const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* np, const quell::fortran::fint* ncon,
             const quell::fortran::fint* nmeas, const double* gamma, const double* a,
             const quell::fortran::fint* lda, const double* b, const quell::fortran::fint* ldb,
             const double* c, const quell::fortran::fint* ldc, const double* d,
             const quell::fortran::fint* ldd, double* ak, const quell::fortran::fint* ldak,
             double* bk, const quell::fortran::fint* ldbk, double* ck,
             const quell::fortran::fint* ldck, double* dk, const quell::fortran::fint* lddk,
             double* rcond, const double* tol, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::flogical* bwork,
             quell::fortran::fint* info);

// SB10DD: H-infinity (sub)optimal controller of a discrete-time plant for a given gamma (Green &
// Limebeer 1995; Petkov, Gu & Konstantinov, Leicester report 99-8, 1999). A, B, C, D are inputs
// only; X and Z return the two Riccati solutions. Needs NP − NMEAS ≥ NCON and M − NCON ≥ NMEAS.
// Called from the control module (src/control/hinfsyn.cpp).
void sb10dd_(const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* np, const quell::fortran::fint* ncon,
             const quell::fortran::fint* nmeas, const double* gamma, const double* a,
             const quell::fortran::fint* lda, const double* b, const quell::fortran::fint* ldb,
             const double* c, const quell::fortran::fint* ldc, const double* d,
             const quell::fortran::fint* ldd, double* ak, const quell::fortran::fint* ldak,
             double* bk, const quell::fortran::fint* ldbk, double* ck,
             const quell::fortran::fint* ldck, double* dk, const quell::fortran::fint* lddk,
             double* x, const quell::fortran::fint* ldx, double* z, const quell::fortran::fint* ldz,
             double* rcond, const double* tol, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::flogical* bwork,
             quell::fortran::fint* info);

// SB10HD (continuous) and SB10ED (discrete): the H2-optimal controller (Zhou, Doyle & Glover,
// "Robust and Optimal Control", 1996, ch. 14 and 21). SB10ED modifies A internally and restores
// it. Both need NP − NMEAS ≥ NCON and M − NCON ≥ NMEAS.
void sb10hd_(const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* np, const quell::fortran::fint* ncon,
             const quell::fortran::fint* nmeas, const double* a, const quell::fortran::fint* lda,
             const double* b, const quell::fortran::fint* ldb, const double* c,
             const quell::fortran::fint* ldc, const double* d, const quell::fortran::fint* ldd,
             double* ak, const quell::fortran::fint* ldak, double* bk,
             const quell::fortran::fint* ldbk, double* ck, const quell::fortran::fint* ldck,
             double* dk, const quell::fortran::fint* lddk, double* rcond, const double* tol,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::flogical* bwork, quell::fortran::fint* info);
void sb10ed_(const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* np, const quell::fortran::fint* ncon,
             const quell::fortran::fint* nmeas, double* a, const quell::fortran::fint* lda,
             const double* b, const quell::fortran::fint* ldb, const double* c,
             const quell::fortran::fint* ldc, const double* d, const quell::fortran::fint* ldd,
             double* ak, const quell::fortran::fint* ldak, double* bk,
             const quell::fortran::fint* ldbk, double* ck, const quell::fortran::fint* ldck,
             double* dk, const quell::fortran::fint* lddk, double* rcond, const double* tol,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::flogical* bwork, quell::fortran::fint* info);

// SB04MD: the continuous Sylvester equation A X + X B = C (Hessenberg–Schur, Golub, Nash & Van
// Loan 1979); SB04QD: the discrete one X + A X B = C. A, B are overwritten by their Hessenberg /
// Schur forms, C by X. IWORK 4N; LDWORK ≥ max(1, 2N² + 8N, 5M, N + M) (SB04MD),
// max(1, 2N² + 9N, 5M, N + M) (SB04QD). INFO in 1..M: DGEES failed; > M: a singular system.
void sb04md_(const quell::fortran::fint* n, const quell::fortran::fint* m, double* a,
             const quell::fortran::fint* lda, double* b, const quell::fortran::fint* ldb, double* c,
             const quell::fortran::fint* ldc, double* z, const quell::fortran::fint* ldz,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fint* info);
void sb04qd_(const quell::fortran::fint* n, const quell::fortran::fint* m, double* a,
             const quell::fortran::fint* lda, double* b, const quell::fortran::fint* ldb, double* c,
             const quell::fortran::fint* ldc, double* z, const quell::fortran::fint* ldz,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fint* info);

// AB09ID: frequency-weighted square-root B&T / SPA model reduction (Enns 1984; Lin & Chiu 1992;
// Varga & Anderson): the ALPHA-stable part reduced minimizing ‖V (G − Gr) W‖, the unstable part
// kept. A, B, C, D are overwritten by the reduced model; AV..CV, AW..CW by minimal realizations.
void ab09id_(const char* dico, const char* jobc, const char* jobo, const char* job,
             const char* weight, const char* equil, const char* ordsel,
             const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* p, const quell::fortran::fint* nv,
             const quell::fortran::fint* pv, const quell::fortran::fint* nw,
             const quell::fortran::fint* mw, quell::fortran::fint* nr, const double* alpha,
             const double* alphac, const double* alphao, double* a, const quell::fortran::fint* lda,
             double* b, const quell::fortran::fint* ldb, double* c, const quell::fortran::fint* ldc,
             double* d, const quell::fortran::fint* ldd, double* av,
             const quell::fortran::fint* ldav, double* bv, const quell::fortran::fint* ldbv,
             double* cv, const quell::fortran::fint* ldcv, const double* dv,
             const quell::fortran::fint* lddv, double* aw, const quell::fortran::fint* ldaw,
             double* bw, const quell::fortran::fint* ldbw, double* cw,
             const quell::fortran::fint* ldcw, const double* dw, const quell::fortran::fint* lddw,
             quell::fortran::fint* ns, double* hsv, const double* tol1, const double* tol2,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fint* iwarn, quell::fortran::fint* info, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len);

// SG03AD: the generalized Lyapunov equation op(A)ᵀ X op(E) + op(E)ᵀ X op(A) = SCALE·Y ('C') or
// op(A)ᵀ X op(A) − op(E)ᵀ X op(E) = SCALE·Y ('D') by QZ and Bartels–Stewart (Penzl 1998);
// TRANS 'T': op(M) = Mᵀ. JOB 'X', FACT 'N': LDWORK ≥ max(1, 4N). INFO 2: QZ failed; 3 / 4: the
// equation is singular (perturbed values used).
void sg03ad_(const char* dico, const char* job, const char* fact, const char* trans,
             const char* uplo, const quell::fortran::fint* n, double* a,
             const quell::fortran::fint* lda, double* e, const quell::fortran::fint* lde, double* q,
             const quell::fortran::fint* ldq, double* z, const quell::fortran::fint* ldz, double* x,
             const quell::fortran::fint* ldx, double* scale, double* sep, double* ferr,
             double* alphar, double* alphai, double* beta, quell::fortran::fint* iwork,
             double* dwork, const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// DGGEV (LAPACK): generalized eigenvalues (α_r + iα_i)/β of the pencil A − λE by QZ; JOBVL =
// JOBVR 'N': no vectors. LWORK ≥ max(1, 8N); −1 is a workspace query. INFO 1..N: QZ failed.
void dggev_(const char* jobvl, const char* jobvr, const quell::fortran::fint* n, double* a,
            const quell::fortran::fint* lda, double* b, const quell::fortran::fint* ldb,
            double* alphar, double* alphai, double* beta, double* vl,
            const quell::fortran::fint* ldvl, double* vr, const quell::fortran::fint* ldvr,
            double* work, const quell::fortran::fint* lwork, quell::fortran::fint* info,
            quell::fortran::fchar_len, quell::fortran::fchar_len);

// For care's Schur method (src/linalg/riccati_schur.cpp, stable_invariant_subspace.cpp):
// DGEES (LAPACK): real Schur form M = Z T Zᵀ (balancing by permutation, Hessenberg reduction,
// Francis QR by DHSEQR); JOBVS 'V' returns Z; SORT 'N' leaves the eigenvalues unordered (SELECT
// and BWORK unreferenced). LWORK = −1 is a workspace query. INFO > 0: the QR algorithm failed.
void dgees_(const char* jobvs, const char* sort,
            quell::fortran::flogical (*select)(const double* wr, const double* wi),
            const quell::fortran::fint* n, double* a, const quell::fortran::fint* lda,
            quell::fortran::fint* sdim, double* wr, double* wi, double* vs,
            const quell::fortran::fint* ldvs, double* work, const quell::fortran::fint* lwork,
            quell::fortran::flogical* bwork, quell::fortran::fint* info, quell::fortran::fchar_len,
            quell::fortran::fchar_len);

// For block_diagonalization.cpp: MB03RD (SLICOT) reduces a real Schur form A to block-diagonal
// form by non-orthogonal similarities whose elementary parts have entries ≤ PMAX (Bavely &
// Stewart 1979); JOBX 'U' postmultiplies X by them; SORT 'S' first groups the eigenvalues within
// TOL (TOL < 0: relative to max |λ|). BLSIZE(1 … NBLCKS) returns the block orders; DWORK(N).
void mb03rd_(const char* jobx, const char* sort, const quell::fortran::fint* n, const double* pmax,
             double* a, const quell::fortran::fint* lda, double* x, const quell::fortran::fint* ldx,
             quell::fortran::fint* nblcks, quell::fortran::fint* blsize, double* wr, double* wi,
             const double* tol, double* dwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// DTRSEN (LAPACK): reorders a real Schur form T so that the SELECTed eigenvalues lead (DTREXC's
// adjacent swaps, Bai & Demmel 1993), Q ← Q W (COMPQ 'V'); M returns their number. JOB 'N': no
// condition numbers, LWORK ≥ max(1, N), LIWORK ≥ 1. INFO 1: a swap was rejected (eigenvalues too
// close), T partly reordered.
void dtrsen_(const char* job, const char* compq, const quell::fortran::flogical* select,
             const quell::fortran::fint* n, double* t, const quell::fortran::fint* ldt, double* q,
             const quell::fortran::fint* ldq, double* wr, double* wi, quell::fortran::fint* m,
             double* s, double* sep, double* work, const quell::fortran::fint* lwork,
             quell::fortran::fint* iwork, const quell::fortran::fint* liwork,
             quell::fortran::fint* info, quell::fortran::fchar_len, quell::fortran::fchar_len);

// DGEMM (BLAS 3): C := alpha op(A) op(B) + beta C.
void dgemm_(const char* transa, const char* transb, const quell::fortran::fint* m,
            const quell::fortran::fint* n, const quell::fortran::fint* k, const double* alpha,
            const double* a, const quell::fortran::fint* lda, const double* b,
            const quell::fortran::fint* ldb, const double* beta, double* c,
            const quell::fortran::fint* ldc, quell::fortran::fchar_len, quell::fortran::fchar_len);

// DGETRF (LAPACK): LU factorization with partial pivoting, P A = L U, blocked. INFO > 0: U(i, i)
// is exactly zero.
void dgetrf_(const quell::fortran::fint* m, const quell::fortran::fint* n, double* a,
             const quell::fortran::fint* lda, quell::fortran::fint* ipiv,
             quell::fortran::fint* info);

// DGECON (LAPACK): estimate of the reciprocal condition number of A from DGETRF's factors
// (NORM '1': in the 1-norm, ANORM = ‖A‖₁ before factorization); WORK 4N, IWORK N.
void dgecon_(const char* norm, const quell::fortran::fint* n, const double* a,
             const quell::fortran::fint* lda, const double* anorm, double* rcond, double* work,
             quell::fortran::fint* iwork, quell::fortran::fint* info, quell::fortran::fchar_len);

// DGETRS (LAPACK): solves op(A) X = B with DGETRF's factors (TRANS 'T': Aᵀ X = B).
void dgetrs_(const char* trans, const quell::fortran::fint* n, const quell::fortran::fint* nrhs,
             const double* a, const quell::fortran::fint* lda, const quell::fortran::fint* ipiv,
             double* b, const quell::fortran::fint* ldb, quell::fortran::fint* info,
             quell::fortran::fchar_len);

// Control-toolbox routines (issue 18): zeros, pole placement, minimal realization, μ bound.
// AB08ND (SLICOT): a regular pencil (AF − λ BF), NU×NU, whose generalized eigenvalues are the
// invariant zeros of (A, B, C, D); EQUIL 'S' balances the system matrix first. A, B, C, D are
// inputs only. INFZ has N entries, KRONR max(N, M) + 1, KRONL max(N, P) + 1, IWORK max(M, P).
void ab08nd_(const char* equil, const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* p, const double* a, const quell::fortran::fint* lda,
             const double* b, const quell::fortran::fint* ldb, const double* c,
             const quell::fortran::fint* ldc, const double* d, const quell::fortran::fint* ldd,
             quell::fortran::fint* nu, quell::fortran::fint* rank, quell::fortran::fint* dinfz,
             quell::fortran::fint* nkror, quell::fortran::fint* nkrol, quell::fortran::fint* infz,
             quell::fortran::fint* kronr, quell::fortran::fint* kronl, double* af,
             const quell::fortran::fint* ldaf, double* bf, const quell::fortran::fint* ldbf,
             const double* tol, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len);

// DGGEV (LAPACK): generalized eigenvalues (ALPHAR + i ALPHAI)/BETA of the pencil (A, B) by QZ;
// JOBVL = JOBVR = 'N': values only, LWORK ≥ 8N (−1 queries). A and B are overwritten.
void dggev_(const char* jobvl, const char* jobvr, const quell::fortran::fint* n, double* a,
            const quell::fortran::fint* lda, double* b, const quell::fortran::fint* ldb,
            double* alphar, double* alphai, double* beta, double* vl,
            const quell::fortran::fint* ldvl, double* vr, const quell::fortran::fint* ldvr,
            double* work, const quell::fortran::fint* lwork, quell::fortran::fint* info,
            quell::fortran::fchar_len, quell::fortran::fchar_len);

// SB01BD (SLICOT): state feedback F with eig(A + B F) the given WR + i WI (Varga's Schur method),
// keeping the eigenvalues with Re < ALPHA ('C') or modulus < ALPHA ('D'); A is overwritten by
// the closed loop's Schur form. NAP assigned, NUP uncontrollable; IWARN counts steps with
// ‖F‖ > 100‖A‖/‖B‖. LDWORK ≥ max(1, 5M, 5N, 2N + 4M).
void sb01bd_(const char* dico, const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* np, const double* alpha, double* a,
             const quell::fortran::fint* lda, const double* b, const quell::fortran::fint* ldb,
             double* wr, double* wi, quell::fortran::fint* nfp, quell::fortran::fint* nap,
             quell::fortran::fint* nup, double* f, const quell::fortran::fint* ldf, double* z,
             const quell::fortran::fint* ldz, const double* tol, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fint* iwarn,
             quell::fortran::fint* info, quell::fortran::fchar_len);

// TB01PD (SLICOT): a minimal (JOB 'M'), controllable ('C') or observable ('O') realization by
// orthogonal staircase reductions; the leading NR×NR of A, NR×M of B, P×NR of C on exit. B needs
// max(M, P) columns and C max(1, M, P) rows (workspace); IWORK N + max(M, P);
// LDWORK ≥ max(1, N + max(N, 3M, 3P)).
void tb01pd_(const char* job, const char* equil, const quell::fortran::fint* n,
             const quell::fortran::fint* m, const quell::fortran::fint* p, double* a,
             const quell::fortran::fint* lda, double* b, const quell::fortran::fint* ldb, double* c,
             const quell::fortran::fint* ldc, quell::fortran::fint* nr, const double* tol,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fint* info, quell::fortran::fchar_len, quell::fortran::fchar_len);

// AB13MD (SLICOT): upper bound on the structured singular value μ of the complex N×N Z for M
// blocks (NBLOCK sizes, ITYPE 1 real / 2 complex), by D (and G) scaling (Fan, Tits & Doyle
// 1991). X has M + MR − 1 entries; IWORK max(4M − 2, N);
// LDWORK ≥ 2N²M − N² + 9M² + NM + 11N + 33M − 11; LZWORK ≥ 6N²M + 12N² + 6M + 6N − 3.
void ab13md_(const char* fact, const quell::fortran::fint* n, const quell::fortran::fcomplex* z,
             const quell::fortran::fint* ldz, const quell::fortran::fint* m,
             const quell::fortran::fint* nblock, const quell::fortran::fint* itype, double* x,
             double* bound, double* d, double* g, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fcomplex* zwork,
             const quell::fortran::fint* lzwork, quell::fortran::fint* info,
             quell::fortran::fchar_len);

// IB01AD (SLICOT): the processed triangular factor R of the block Hankel matrices of input-output
// data (METH 'M' MOESP, 'N' N4SID; ALG 'C' Cholesky of the correlation matrix; BATCH 'O' one
// block; CTRL 'N') and the singular values SV (L·NOBR) that estimate the order N (TOL < 0: the
// largest logarithmic gap). INFO 1: a fast algorithm failed (QR used: IWARN), 2: the SVD did
// not converge.
void ib01ad_(const char* meth, const char* alg, const char* jobd, const char* batch,
             const char* conct, const char* ctrl, const quell::fortran::fint* nobr,
             const quell::fortran::fint* m, const quell::fortran::fint* l,
             const quell::fortran::fint* nsmp, const double* u, const quell::fortran::fint* ldu,
             const double* y, const quell::fortran::fint* ldy, quell::fortran::fint* n, double* r,
             const quell::fortran::fint* ldr, double* sv, const double* rcond, const double* tol,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fint* iwarn, quell::fortran::fint* info, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// IB01BD (SLICOT): A, C, B, D of order N from IB01AD's R (JOB 'A'; JOBCK 'N': no covariances or
// Kalman gain). INFO 2: the SVD did not converge, 3: a singular triangular matrix.
void ib01bd_(const char* meth, const char* job, const char* jobck, const quell::fortran::fint* nobr,
             const quell::fortran::fint* n, const quell::fortran::fint* m,
             const quell::fortran::fint* l, const quell::fortran::fint* nsmpl, double* r,
             const quell::fortran::fint* ldr, double* a, const quell::fortran::fint* lda, double* c,
             const quell::fortran::fint* ldc, double* b, const quell::fortran::fint* ldb, double* d,
             const quell::fortran::fint* ldd, double* q, const quell::fortran::fint* ldq,
             double* ry, const quell::fortran::fint* ldry, double* s,
             const quell::fortran::fint* lds, double* k, const quell::fortran::fint* ldk,
             const double* tol, quell::fortran::fint* iwork, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::flogical* bwork,
             quell::fortran::fint* iwarn, quell::fortran::fint* info, quell::fortran::fchar_len,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// SG03BD (SLICOT): the Cholesky factor U of the solution of the stable generalized Lyapunov
// equation, op(A)ᵀ X op(E) + op(E)ᵀ X op(A) = −SCALE² op(B)ᵀ op(B) (DICO 'C') or
// op(A)ᵀ X op(A) − op(E)ᵀ X op(E) = −SCALE² op(B)ᵀ op(B) ('D'), X = op(U)ᵀ op(U), by Penzl's
// extension of Hammarling's method on the QZ form (FACT 'N': computed here). TRANS 'N': op(K) =
// K, B M×N in an array of max(1, M, N) rows and N columns; U (N×N, upper triangular) overwrites
// it. LDWORK ≥ max(1, 4N, 6N − 6). INFO 1: (nearly) singular pencil, perturbed; 4: QZ failed;
// 5/6: the pencil is not c-/d-stable.
void sg03bd_(const char* dico, const char* fact, const char* trans, const quell::fortran::fint* n,
             const quell::fortran::fint* m, double* a, const quell::fortran::fint* lda, double* e,
             const quell::fortran::fint* lde, double* q, const quell::fortran::fint* ldq, double* z,
             const quell::fortran::fint* ldz, double* b, const quell::fortran::fint* ldb,
             double* scale, double* alphar, double* alphai, double* beta, double* dwork,
             const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len, quell::fortran::fchar_len);

// AG08BD (SLICOT): from the system pencil [A − λE, B; C, D] (A, E L×N), a regular pencil
// Af − λEf (the leading NFZ×NFZ of A and E on exit) whose generalized eigenvalues are the finite
// Smith zeros, with the infinite zeros (NIZ; INFZ(i) divisors of degree i, i ≤ DINFZ), the right
// and left Kronecker indices (KRONR, KRONL) and the multiplicities of infinite eigenvalues (INFE)
// (Misra, Van Dooren & Varga, Automatica 30, 1994). B and C are overwritten. INFZ N + 1, KRONR
// N + M + 1, INFE 1 + min(L + P, N + M), KRONL L + P + 1, IWORK N + max(1, M); LDWORK ≥
// max(4(L + N), max(L + P, M + N)(M + N) + max(1, 5 max(L + P, M + N))) with EQUIL 'S'.
void ag08bd_(const char* equil, const quell::fortran::fint* l, const quell::fortran::fint* n,
             const quell::fortran::fint* m, const quell::fortran::fint* p, double* a,
             const quell::fortran::fint* lda, double* e, const quell::fortran::fint* lde, double* b,
             const quell::fortran::fint* ldb, double* c, const quell::fortran::fint* ldc,
             const double* d, const quell::fortran::fint* ldd, quell::fortran::fint* nfz,
             quell::fortran::fint* nrank, quell::fortran::fint* niz, quell::fortran::fint* dinfz,
             quell::fortran::fint* nkror, quell::fortran::fint* ninfe, quell::fortran::fint* nkrol,
             quell::fortran::fint* infz, quell::fortran::fint* kronr, quell::fortran::fint* infe,
             quell::fortran::fint* kronl, const double* tol, quell::fortran::fint* iwork,
             double* dwork, const quell::fortran::fint* ldwork, quell::fortran::fint* info,
             quell::fortran::fchar_len);

// For care's Newton step in the Schur basis (src/linalg/closed_loop_schur.cpp): DTRSYL
// (LAPACK) solves op(A) X + ISGN X op(B) = SCALE C for quasi upper triangular A (M×M) and B
// (N×N), X overwriting C; SCALE ≤ 1 avoids overflow. INFO 1: A and −ISGN B have close
// eigenvalues, perturbed values were used.
void dtrsyl_(const char* trana, const char* tranb, const quell::fortran::fint* isgn,
             const quell::fortran::fint* m, const quell::fortran::fint* n, const double* a,
             const quell::fortran::fint* lda, const double* b, const quell::fortran::fint* ldb,
             double* c, const quell::fortran::fint* ldc, double* scale, quell::fortran::fint* info,
             quell::fortran::fchar_len, quell::fortran::fchar_len);

// For quell::set_blas_threads and blas_threads (src/linalg/blas_threads.cpp): OpenBLAS's C
// extensions that set and read the size of its own thread pool (OpenBLAS FAQ, "How can I use
// OpenBLAS in multi-threaded applications?"). Weak: with a BLAS that does not have them, the
// addresses are null.
__attribute__((weak)) void openblas_set_num_threads(int num_threads);
__attribute__((weak)) int openblas_get_num_threads();

// For μ-synthesis's D scales (src/linalg/minimum_phase_fit.cpp): SB10YD (SLICOT) fits frequency
// data (RFRDAT + j IFRDAT at OMEGA, LENDAT ≥ 2 points, ascending, ≥ 0) by a stable minimum-phase
// SISO system of order N (N ≤ LENDAT − 1; on exit the order obtained) with FLAG = 1: A (N×N,
// upper Hessenberg), B, C (N), D (1). Only the magnitude of the data is used (complex cepstrum,
// Oppenheim & Schafer 1989; least squares by DGELSY). IWORK max(2, 2N + 1), LDWORK and LZWORK as
// its documentation gives. INFO 1..6: a bilinear transformation, the poles, the inverse system
// (D ≈ 0), the zeros or the realization could not be computed.
void sb10yd_(const quell::fortran::fint* discfl, const quell::fortran::fint* flag,
             const quell::fortran::fint* lendat, const double* rfrdat, const double* ifrdat,
             const double* omega, quell::fortran::fint* n, double* a,
             const quell::fortran::fint* lda, double* b, double* c, double* d, const double* tol,
             quell::fortran::fint* iwork, double* dwork, const quell::fortran::fint* ldwork,
             quell::fortran::fcomplex* zwork, const quell::fortran::fint* lzwork,
             quell::fortran::fint* info);

}  // extern "C"
