"""The vocal tract: Webster's lossless horn equation, its FEM discretisation and resonances.

Paper, "Vocal tract" and "Numerical realization". The velocity potential ``Ψ(s, t)`` on
``s ∈ [0, ℓ]`` (glottis to lips) satisfies::

    Ψ_tt − (c²/A) (A Ψ_s)_s = 0,   Ψ_s(0, t) = −κ v_o(t),   Ψ_t(ℓ, t) + θ c Ψ_s(ℓ, t) = 0,

with the sound pressure ``p = ρ Ψ_t`` and the counter pressure ``p_c = ρ Ψ_t(0, t)``;
``κ = 1`` is the paper's inlet condition, ``κ = h H1 / A(0)`` lets the glottal volume
flow ``h H1 v_o`` enter the tract (see ``simulator.tract.inlet_volume_flow_matched``).
Multiplying by ``A φ`` and integrating by parts (the energy inner product of the
equation) gives, with piecewise-linear elements,

    M Ψ̈ + C Ψ̇ + c² K Ψ = c² A(0) κ v_o e_0,    C = (c/θ) A(ℓ) e_N e_Nᵀ,

``M`` the A-weighted consistent mass matrix and ``K`` the A-weighted stiffness matrix
(both tridiagonal; ``A`` is constant on each element, its value at the element
midpoint of the area function interpolated linearly between section centres). Time
stepping is Crank–Nicolson for the first-order pair ``(Ψ, Π = Ψ̇)``; the constant
tridiagonal matrix ``M + dt/2 C + dt²/4 c² K`` is factorised once (a twisted Thomas
factorisation, see :class:`CrankNicolson`) and each step costs two tridiagonal
products and one elimination from both ends towards the middle and back.
With ``C = 0`` and no source the scheme conserves ``½ ΠᵀMΠ + ½ c² ΨᵀKΨ`` exactly.

Length: over 500 lines because the tract is one physical element (pyLeTalker's one module
per element): its area functions, the FEM assembly, both time-stepping forms (nodal and
modal) and its resonances share the matrices and are tested together.

The compiled loop runs the *same* Crank–Nicolson map in its eigenbasis
(:class:`ModalCrankNicolson`): one step is the linear map ``z ← A z + b u`` of the state
``z = (Ψ, Π)`` with the scalar input ``u = v_o(t_n) + v_o(t_{n+1})`` (only the inlet load
changes from step to step), so with ``A = V Λ V⁻¹`` each step is ``y ← Λ y + V⁻¹ b u``
on the 2(N + 1) modal coordinates (independent: no elimination chain), and
``Π(0)``, ``Π(ℓ)`` are two fixed linear combinations of ``y``. This is not a truncation
(every mode is kept); it differs from the tridiagonal solve by round-off only (the
eigenbasis of the Ψ-scaled state has a condition number of a few tens).

``θ → 0`` is a pressure-release (``p = 0``) lip end, ``θ → ∞`` a closed end, ``θ = 1`` a
matched (fully absorbing) termination.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from numba import njit
from scipy import linalg

AREA_COLUMNS = ("section", "distance_from_glottis_cm", "length_cm", "area_cm2")


@dataclass(frozen=True)
class AreaFunction:
    """A tabulated area function: piecewise constant sections from glottis to lips.

    Attributes
    ----------
    name : str
        Label (e.g. ``oe_standin``).
    lengths_m : ndarray
        Length of each section (m).
    areas_m2 : ndarray
        Cross-sectional area of each section (m²).
    """

    name: str
    lengths_m: np.ndarray
    areas_m2: np.ndarray

    @property
    def length_m(self) -> float:
        """Total tract length ℓ (m)."""
        return float(self.lengths_m.sum())

    def area_at(self, s_m: np.ndarray) -> np.ndarray:
        """Area A(s) (m²) at distances ``s_m`` (m) from the glottis.

        Piecewise linear through the section centres, constant over the outer half of
        the first and the last section (this reproduces the resonance table of the
        area-function README to a fraction of a percent).
        """
        centres = np.cumsum(self.lengths_m) - 0.5 * self.lengths_m
        return np.interp(s_m, centres, self.areas_m2)

    def scaled(self, length_scale: float = 1.0, area_scale: float = 1.0) -> AreaFunction:
        """The same shape with all lengths times ``length_scale``, areas times ``area_scale``."""
        return AreaFunction(self.name, self.lengths_m * length_scale, self.areas_m2 * area_scale)


def read_area_function(path: str | Path, name: str | None = None) -> AreaFunction:
    """Read an area-function CSV (columns ``section, distance_from_glottis_cm, length_cm, area_cm2``).

    Raises
    ------
    ValueError
        Missing columns or a non-positive length/area; the message names the file and row.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(
            f"area function {path} does not exist (see src/modallock/data/area_functions/SOURCES.md)"
        )
    table = pd.read_csv(path)
    missing = [c for c in AREA_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"{path}: missing column(s) {', '.join(missing)}; expected {', '.join(AREA_COLUMNS)}")
    for col in ("length_cm", "area_cm2"):
        bad = np.flatnonzero(~(table[col].to_numpy(float) > 0))
        if bad.size:
            raise ValueError(f"{path}, row {bad[0] + 1}: {col} must be > 0, got {table[col].iloc[bad[0]]}")
    return AreaFunction(
        name or path.stem,
        table["length_cm"].to_numpy(float) * 1e-2,
        table["area_cm2"].to_numpy(float) * 1e-4,
    )


@dataclass(frozen=True)
class TractFEM:
    """Tridiagonal FEM matrices of Webster's equation on ``n_elements`` equal elements.

    Attributes
    ----------
    nodes_m : ndarray
        Node positions (m), ``n_elements + 1`` of them.
    m_diag, m_off, k_diag, k_off : ndarray
        Diagonals and off-diagonals of the A-weighted mass (m³) and stiffness (m) matrices.
    area_glottis_m2, area_lips_m2 : float
        A(0) and A(ℓ) (m²).
    c : float
        Sound speed (m/s).
    """

    nodes_m: np.ndarray
    m_diag: np.ndarray
    m_off: np.ndarray
    k_diag: np.ndarray
    k_off: np.ndarray
    area_glottis_m2: float
    area_lips_m2: float
    c: float

    @property
    def n_nodes(self) -> int:
        return len(self.nodes_m)

    def dense(self) -> tuple[np.ndarray, np.ndarray]:
        """Dense ``(M, K)`` (for eigenvalue problems and tests)."""
        m = np.diag(self.m_diag) + np.diag(self.m_off, 1) + np.diag(self.m_off, -1)
        k = np.diag(self.k_diag) + np.diag(self.k_off, 1) + np.diag(self.k_off, -1)
        return m, k


def assemble(area: AreaFunction, n_elements: int, c: float) -> TractFEM:
    """Assemble the piecewise-linear FEM matrices of Webster's equation for ``area``.

    Parameters
    ----------
    area : AreaFunction
        The tract.
    n_elements : int
        Number of equal elements N (the paper: 100).
    c : float
        Sound speed (m/s).
    """
    nodes = np.linspace(0.0, area.length_m, n_elements + 1)
    he = np.diff(nodes)
    ae = area.area_at(0.5 * (nodes[:-1] + nodes[1:]))
    m_diag = np.zeros(n_elements + 1)
    k_diag = np.zeros(n_elements + 1)
    m_diag[:-1] += ae * he / 3.0
    m_diag[1:] += ae * he / 3.0
    k_diag[:-1] += ae / he
    k_diag[1:] += ae / he
    return TractFEM(
        nodes_m=nodes,
        m_diag=m_diag,
        m_off=ae * he / 6.0,
        k_diag=k_diag,
        k_off=-ae / he,
        area_glottis_m2=float(area.areas_m2[0]),
        area_lips_m2=float(area.areas_m2[-1]),
        c=float(c),
    )


def resonances_open(fem: TractFEM, n: int = 3) -> np.ndarray:
    """Lowest ``n`` resonances (Hz): closed at the glottis, ``p = 0`` at the lips (θ → 0).

    The generalised eigenvalue problem ``c² K φ = ω² M φ`` with the lip node removed.
    """
    m, k = fem.dense()
    w2 = linalg.eigh(fem.c**2 * k[:-1, :-1], m[:-1, :-1], eigvals_only=True)
    return np.sqrt(np.sort(w2)[:n]) / (2.0 * np.pi)


def lip_damping(fem: TractFEM, theta: float) -> float:
    """The lip entry ``(c/θ) A(ℓ)`` of the damping matrix C (m³/s); 0 for θ = inf (closed)."""
    return 0.0 if np.isinf(theta) else fem.c / theta * fem.area_lips_m2


def resonances(
    fem: TractFEM, theta: float, n: int = 3, glottal_stiffness_m: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """Resonances (Hz) and −3 dB bandwidths (Hz) of the tract with the lip resistance θ.

    The quadratic eigenvalue problem ``(λ² M + λ C + c² K) φ = 0`` of the discretised
    Webster operator with both boundary conditions (the paper's F1 is the lowest);
    a mode ``exp(λ t)``, ``λ = −σ + iω``, has frequency ``ω/2π`` and bandwidth ``σ/π``.
    The zero-frequency (rigid potential) mode is skipped.

    ``glottal_stiffness_m`` (m), added to ``K`` at the glottal node, opens the glottis: a
    channel of area ``A_g`` and depth ``d`` to a constant subglottal pressure (a mass of air,
    ``p(0) = −(ρ d/A_g) dU/dt``) adds ``A_g/d``; 0 is the closed glottis of the paper's F1,
    and the end tends to ``p = 0`` as it grows.
    """
    m, k = fem.dense()
    if glottal_stiffness_m:
        k = k.copy()
        k[0, 0] += glottal_stiffness_m
    nn = fem.n_nodes
    cmat = np.zeros((nn, nn))
    cmat[-1, -1] = lip_damping(fem, theta)
    minv = np.linalg.inv(m)
    a = np.block([[np.zeros((nn, nn)), np.eye(nn)], [-(fem.c**2) * minv @ k, -minv @ cmat]])
    lam = np.linalg.eigvals(a)
    lam = lam[lam.imag > 1e-6 * fem.c / fem.nodes_m[-1]]
    order = np.argsort(lam.imag)[:n]
    return lam.imag[order] / (2 * np.pi), -lam.real[order] / np.pi


@dataclass(frozen=True)
class CrankNicolson:
    """Factorised Crank–Nicolson step of the tract (arrays passed to the compiled loop).

    ``S = M + dt/2 C + dt²/4 c² K`` is factorised from both ends towards the middle row
    ``m = n // 2`` (a "twisted" Thomas factorisation: two independent elimination chains,
    which the CPU runs side by side): ``s_sub`` holds the off-diagonal of S, ``s_cprime``
    the multipliers (``c_i/den_i`` above row m, ``a_i/den_i`` below it) and ``s_inv`` the
    inverse pivots (row m: of the middle pivot); ``s_low`` the eliminated coupling to
    the previous row of each chain times the pivot inverse (so that each link of the
    chain is one multiply-add). ``b_*`` are the diagonals of
    ``B = M − dt/2 C − dt²/4 c² K``; ``s_diag`` is the diagonal of S.
    """

    b_diag: np.ndarray
    b_off: np.ndarray
    k_diag: np.ndarray
    k_off: np.ndarray
    s_sub: np.ndarray
    s_cprime: np.ndarray
    s_inv: np.ndarray
    s_low: np.ndarray
    s_diag: np.ndarray
    dt: float
    c2: float
    source_gain: float  # c² A(0) (m⁴/s²) times dt/2


def crank_nicolson(fem: TractFEM, theta: float, dt: float, inlet_gain: float = 1.0) -> CrankNicolson:
    """Prepare the Crank–Nicolson matrices of ``fem`` for the lip resistance θ and step ``dt`` (s).

    ``inlet_gain`` κ sets the glottal boundary condition ``Ψ_s(0) = −κ v_o`` (κ = 1: the
    paper's form; κ = h H1 / A(0): the volume flow ``h H1 v_o`` enters the tract).
    """
    c2 = fem.c**2
    cl = lip_damping(fem, theta)
    s_diag = fem.m_diag + 0.25 * dt**2 * c2 * fem.k_diag
    s_off = fem.m_off + 0.25 * dt**2 * c2 * fem.k_off
    b_diag = fem.m_diag - 0.25 * dt**2 * c2 * fem.k_diag
    b_off = fem.m_off - 0.25 * dt**2 * c2 * fem.k_off
    s_diag = s_diag.copy()
    b_diag = b_diag.copy()
    s_diag[-1] += 0.5 * dt * cl
    b_diag[-1] -= 0.5 * dt * cl
    n = len(s_diag)
    m = n // 2
    cprime = np.zeros(n)
    inv = np.zeros(n)
    for i in range(m):  # top chain, rows 0 .. m-1: multipliers c_i / den_i
        den = s_diag[i] - (s_off[i - 1] * cprime[i - 1] if i > 0 else 0.0)
        inv[i] = 1.0 / den
        cprime[i] = s_off[i] * inv[i]
    for i in range(n - 1, m, -1):  # bottom chain, rows n-1 .. m+1: multipliers a_i / den_i
        den = s_diag[i] - (s_off[i] * cprime[i + 1] if i < n - 1 else 0.0)
        inv[i] = 1.0 / den
        cprime[i] = s_off[i - 1] * inv[i]
    den = (
        s_diag[m] - (s_off[m - 1] * cprime[m - 1] if m > 0 else 0.0) - (s_off[m] * cprime[m + 1] if m < n - 1 else 0.0)
    )
    inv[m] = 1.0 / den
    low = np.zeros(n)
    low[1:m] = s_off[: m - 1] * inv[1:m]
    low[m + 1 : n - 1] = s_off[m + 1 : n - 1] * inv[m + 1 : n - 1]
    return CrankNicolson(
        b_diag=b_diag,
        b_off=b_off,
        k_diag=fem.k_diag.copy(),
        k_off=fem.k_off.copy(),
        s_sub=s_off.copy(),
        s_cprime=cprime,
        s_inv=inv,
        s_low=low,
        s_diag=s_diag,
        dt=dt,
        c2=c2,
        source_gain=0.5 * dt * c2 * fem.area_glottis_m2 * inlet_gain,
    )


@njit(cache=True, fastmath=True)
def cn_step(
    psi, pi, v_old, v_new, b_diag, b_off, k_diag, k_off, s_sub, s_cprime, s_inv, s_low, dt, c2, source_gain, work
):
    """One Crank–Nicolson step of the tract in place; returns nothing.

    Parameters
    ----------
    psi, pi : ndarray
        Nodal velocity potential Ψ (m²/s) and its time derivative Π (m²/s²), updated.
    v_old, v_new : float
        Glottal flow velocity v_o (m/s) at the start and end of the step.
    work : ndarray
        Scratch array of the same length.
    """
    n = psi.shape[0]
    m = n // 2
    g = dt * c2
    # rhs = B Π − dt c² K Ψ + dt/2 c² A(0) κ (v_old + v_new) e_0 (branch-free interior loop)
    work[0] = (
        b_diag[0] * pi[0]
        - g * k_diag[0] * psi[0]
        + b_off[0] * pi[1]
        - g * k_off[0] * psi[1]
        + source_gain * (v_old + v_new)
    )
    for i in range(1, n - 1):
        work[i] = (
            b_diag[i] * pi[i]
            + b_off[i - 1] * pi[i - 1]
            + b_off[i] * pi[i + 1]
            - g * (k_diag[i] * psi[i] + k_off[i - 1] * psi[i - 1] + k_off[i] * psi[i + 1])
        )
    work[n - 1] = (
        b_diag[n - 1] * pi[n - 1]
        + b_off[n - 2] * pi[n - 2]
        - g * (k_diag[n - 1] * psi[n - 1] + k_off[n - 2] * psi[n - 2])
    )
    # twisted elimination: the top chain (rows 0..m-1) and the bottom chain (rows
    # n-1..m+1) run side by side, then the middle row
    yt = work[0] * s_inv[0]
    work[0] = yt
    yb = work[n - 1] * s_inv[n - 1]
    work[n - 1] = yb
    n_top = m
    n_bot = n - 1 - m
    k_both = min(n_top, n_bot)
    for k in range(1, k_both):
        i = k
        j = n - 1 - k
        yt = work[i] * s_inv[i] - s_low[i] * yt
        work[i] = yt
        yb = work[j] * s_inv[j] - s_low[j] * yb
        work[j] = yb
    for i in range(k_both, n_top):
        yt = work[i] * s_inv[i] - s_low[i] * yt
        work[i] = yt
    for j in range(n - 1 - k_both, m, -1):
        yb = work[j] * s_inv[j] - s_low[j] * yb
        work[j] = yb
    xm = (work[m] - s_sub[m - 1] * work[m - 1] - s_sub[m] * work[m + 1]) * s_inv[m]
    work[m] = xm
    # back substitution outwards from the middle, both halves side by side
    xt = xm
    xb = xm
    for k in range(1, k_both + 1):
        i = m - k
        j = m + k
        xt = work[i] - s_cprime[i] * xt
        work[i] = xt
        xb = work[j] - s_cprime[j] * xb
        work[j] = xb
    for i in range(m - k_both - 1, -1, -1):
        xt = work[i] - s_cprime[i] * xt
        work[i] = xt
    for j in range(m + k_both + 1, n):
        xb = work[j] - s_cprime[j] * xb
        work[j] = xb
    # Ψ update with the trapezoidal rule
    h = 0.5 * dt
    for i in range(n):
        psi[i] += h * (pi[i] + work[i])
        pi[i] = work[i]


#: fastmath flags that are safe here: reassociation (vectorised sums), contraction (FMA),
#: reciprocal and signed-zero freedom. Not ``nnan``/``ninf``: the loop checks for
#: non-finite states, and those flags would let the compiler assume them away.
SAFE_FASTMATH = {"reassoc", "contract", "arcp", "nsz"}

#: Largest condition number of the eigenvector matrix accepted by
#: :func:`modal_crank_nicolson` (the lossy tracts here have about 35; the closed
#: lossless tract, a Jordan block, about 8e7).
MAX_EIGVEC_CONDITION = 1e6

#: Rows of :attr:`ModalCrankNicolson.table`.
MODAL_ROWS = ("lam_re", "lam_im", "b_re", "b_im", "w0_re", "w0_im", "wl_re", "wl_im")


def transition_matrix(cn: CrankNicolson) -> tuple[np.ndarray, np.ndarray]:
    """The Crank–Nicolson step as ``z ← A z + b u``, ``z = (Ψ, Π)``, ``u = v_old + v_new``.

    Dense ``A`` (2n x 2n) and ``b`` (2n,) built from the factorised matrices of ``cn``
    (the same arithmetic as :func:`cn_step`, written as matrices).
    """
    n = len(cn.b_diag)

    def tri(d, o):
        return np.diag(d) + np.diag(o, 1) + np.diag(o, -1)

    b_mat = tri(cn.b_diag, cn.b_off)
    k_mat = tri(cn.k_diag, cn.k_off)
    s = tri(cn.s_diag, cn.s_sub)
    g = cn.dt * cn.c2
    s_inv_b = np.linalg.solve(s, b_mat)
    s_inv_k = np.linalg.solve(s, g * k_mat)
    r = np.linalg.solve(s, np.eye(n)[0]) * cn.source_gain
    h = 0.5 * cn.dt
    a = np.zeros((2 * n, 2 * n))
    a[n:, :n] = -s_inv_k
    a[n:, n:] = s_inv_b
    a[:n, :n] = np.eye(n) - h * s_inv_k
    a[:n, n:] = h * (np.eye(n) + s_inv_b)
    return a, np.concatenate([h * r, r])


@dataclass(frozen=True)
class ModalCrankNicolson:
    """The Crank–Nicolson map of the tract in its eigenbasis (see the module docstring).

    The state is ``z = (Ψ/dt, Π)`` (Ψ scaled by 1/dt, which makes the eigenbasis well
    conditioned). Real eigenvalues keep one real coordinate; each complex-conjugate pair
    keeps the coordinate of its eigenvalue with positive imaginary part, and its share of
    ``z`` is twice the real part. :attr:`table` holds, per kept mode, the eigenvalue, the
    input vector ``V⁻¹ b`` and the output weights of ``Π(0)`` and ``Π(ℓ)`` (rows
    :data:`MODAL_ROWS`; the weights include the factor 2 of a pair, and the rigid mode
    ``Ψ = const``, ``λ = 1``, whose Π part vanishes, gets weight exactly 0).

    Attributes
    ----------
    table : ndarray (8, n_modes)
        Rows ``lam_re, lam_im, b_re, b_im, w0_re, w0_im, wl_re, wl_im``.
    vectors : ndarray (2n, n_modes), complex
        The kept eigenvectors (columns) in the scaled state.
    inverse : ndarray (n_modes, 2n), complex
        The matching rows of ``V⁻¹``.
    factor : ndarray (n_modes,)
        1 for a real mode, 2 for a pair.
    dt : float
        Time step (s).
    """

    table: np.ndarray
    vectors: np.ndarray
    inverse: np.ndarray
    factor: np.ndarray
    dt: float

    @property
    def n_nodes(self) -> int:
        return self.vectors.shape[0] // 2

    @property
    def n_modes(self) -> int:
        return self.table.shape[1]

    def to_modal(self, psi: np.ndarray, pi: np.ndarray) -> np.ndarray:
        """Modal coordinates of the state (Ψ, Π): ``2 n_modes`` reals, (re, im) of each mode in turn."""
        z = np.concatenate([np.asarray(psi, float) / self.dt, np.asarray(pi, float)])
        y = np.einsum("ij,j->i", self.inverse, z)  # einsum, not BLAS: see from_modal
        return np.ascontiguousarray(np.column_stack([y.real, y.imag]).ravel())

    def from_modal(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The state ``(Ψ, Π)`` of modal coordinates ``y`` (see :meth:`to_modal`)."""
        # einsum's own loop rather than a BLAS call: after one, the BLAS worker threads spin
        # for a while and take CPU from the compiled loop that runs next (measured: +60 %)
        z = np.einsum("ij,j->i", self.vectors, (y[0::2] + 1j * y[1::2]) * self.factor).real
        n = self.n_nodes
        return z[:n] * self.dt, z[n:]


def modal_crank_nicolson(cn: CrankNicolson, n_nodes: int) -> ModalCrankNicolson:
    """Diagonalise the Crank–Nicolson map of ``cn`` (see :class:`ModalCrankNicolson`).

    Raises
    ------
    ValueError
        If the map is not diagonalisable to working accuracy (e.g. the closed, lossless
        tract, θ = ∞, whose rigid modes form a Jordan block): use :func:`cn_step` there.
    """
    a, b = transition_matrix(cn)
    n = n_nodes
    scale = np.concatenate([np.full(n, 1.0 / cn.dt), np.ones(n)])
    a_s = scale[:, None] * a / scale[None, :]
    lam, vec = np.linalg.eig(a_s)
    cond = np.linalg.cond(vec)
    if not np.isfinite(cond) or cond > MAX_EIGVEC_CONDITION:
        raise ValueError(f"Crank–Nicolson map is not diagonalisable to working accuracy (cond(V) = {cond:.3g})")
    inv = np.linalg.inv(vec)
    keep = lam.imag >= 0.0
    lam, vec, inv = lam[keep], vec[:, keep], inv[keep]
    factor = np.where(lam.imag > 0.0, 2.0, 1.0)
    beta = inv @ (scale * b)
    w0 = vec[n] * factor
    wl = vec[2 * n - 1] * factor
    rigid = np.abs(lam - 1.0) < 1e-9
    w0[rigid] = 0.0
    wl[rigid] = 0.0
    # Re(w y) = w_re y_re − w_im y_im
    table = np.vstack([lam.real, lam.imag, beta.real, beta.imag, w0.real, w0.imag, wl.real, wl.imag])
    return ModalCrankNicolson(np.ascontiguousarray(table), vec, inv, factor, cn.dt)


def wall_decay_rate(freq_hz: np.ndarray, closed_tract_resonance_hz: float, resistance_over_mass_s: float) -> np.ndarray:
    """Decay rate σ (1/s) that yielding walls add to a tract resonance at ``freq_hz`` (Hz).

    A mass-dominated wall (mass ``m_w`` and resistance ``r_w`` per unit area; Ishizaka,
    French & Flanagan 1975, JASA 57:1193) admits a volume velocity ``W p / Z_w`` per unit
    length; at a resonance well above the closed-tract resonance ``f_w`` (where the wall
    mass and the air's compliance resonate, Fant 1972) its conductance
    ``r_w / (ω m_w)²`` gives the mode the decay rate ``σ = ½ (f_w/f)² r_w/m_w``, i.e. a
    bandwidth ``σ/π`` that falls as ``1/f²`` (large for F1 of close vowels, small above).
    """
    f = np.asarray(freq_hz, float)
    return np.where(
        f > 0.0, 0.5 * (closed_tract_resonance_hz / np.maximum(f, 1e-30)) ** 2 * resistance_over_mass_s, 0.0
    )


def with_wall_loss(
    modal: ModalCrankNicolson, closed_tract_resonance_hz: float, resistance_over_mass_s: float
) -> ModalCrankNicolson:
    """The modal map with the yielding-wall loss of :func:`wall_decay_rate` on every mode.

    Each oscillating mode's eigenvalue ``λ`` of the Crank–Nicolson map is multiplied by
    ``exp(−σ(f) dt)``, ``f`` the mode's frequency (``ω = (2/dt) tan(arg λ / 2)``, the
    frequency the trapezoidal rule maps to ``arg λ``): its frequency is kept and its
    bandwidth grows by ``σ/π``. A modal damping, because the wall's ``1/f²`` law is the
    response of a wall mass, which a damping matrix on the potential alone cannot give;
    the input and output weights (the mode shapes) are those of the lossless-wall tract.
    Real modes (the rigid potential) are unchanged.
    """
    table = modal.table.copy()
    lam = table[0] + 1j * table[1]
    omega = 2.0 / modal.dt * np.tan(0.5 * np.abs(np.angle(lam)))
    sigma = np.where(
        table[1] > 0.0, wall_decay_rate(omega / (2 * np.pi), closed_tract_resonance_hz, resistance_over_mass_s), 0.0
    )
    lam = lam * np.exp(-sigma * modal.dt)
    table[0], table[1] = lam.real, lam.imag
    return ModalCrankNicolson(np.ascontiguousarray(table), modal.vectors, modal.inverse, modal.factor, modal.dt)


@njit(cache=True, fastmath=SAFE_FASTMATH)
def modal_step(y, u, table):
    """One Crank–Nicolson step in modal coordinates, in place; returns ``(Π(0), Π(ℓ))``.

    Parameters
    ----------
    y : ndarray (2 n_modes,)
        Real and imaginary parts of the modal coordinates, interleaved (this layout
        ran 20 % faster than two separate rows).
    u : float
        ``v_o(t_n) + v_o(t_{n+1})`` (m/s).
    table : ndarray (8, n_modes)
        :attr:`ModalCrankNicolson.table`.
    """
    pi0 = 0.0
    pil = 0.0
    for k in range(table.shape[1]):
        a = y[2 * k]
        b = y[2 * k + 1]
        yr = table[0, k] * a - table[1, k] * b + table[2, k] * u
        yi = table[0, k] * b + table[1, k] * a + table[3, k] * u
        y[2 * k] = yr
        y[2 * k + 1] = yi
        pi0 += table[4, k] * yr - table[5, k] * yi
        pil += table[6, k] * yr - table[7, k] * yi
    return pi0, pil


def energy(fem: TractFEM, psi: np.ndarray, pi: np.ndarray) -> float:
    """Discrete acoustic energy ``½ ΠᵀMΠ + ½ c² ΨᵀKΨ`` (times ρ: J; here per unit density)."""
    m, k = fem.dense()
    return 0.5 * pi @ m @ pi + 0.5 * fem.c**2 * psi @ k @ psi
