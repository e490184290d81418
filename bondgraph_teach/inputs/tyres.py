"""Tyre lateral-force characteristics: linear cornering stiffness and the Magic Formula.

Sign convention (used by every model in the package): the slip angle alpha is defined so
that a positive alpha gives a positive lateral force, Fy = C_alpha * alpha near zero.
The force acts in the direction that reduces the slip. In the single-track model the
front slip angle is alpha_f = delta - (v + a r)/u and Fy_f = C_f alpha_f. Angles in radians,
forces in newtons.

* :class:`LinearTyre`: Fy = C_alpha alpha.
* :class:`MagicFormula`: Fy = D sin(C atan(B alpha - E (B alpha - atan(B alpha)))),
  Pacejka's formula without shifts; :meth:`MagicFormula.law` gives it as a SymPy
  expression, to be attached to a bond-graph R element.
* :func:`magic_formula_for_load`: B, C, D, E from the load, with the lateral coefficients
  of Bakker, Nyborg & Pacejka (1987), :data:`BAKKER_1987_LATERAL`.
* :func:`teaching_tyre`: a simple load-proportional set for exercises.
* :func:`axle_tyre`: the two tyres of an axle as one characteristic.

>>> tyre = magic_formula_for_load(4000.0)
>>> round(tyre.cornering_stiffness)     # N/rad at 4 kN
58862
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import sympy as sp
from scipy import optimize

from ..core.errors import ParameterError
from ..core.values import as_number

__all__ = [
    "BAKKER_1987_LATERAL",
    "TEACHING_LATERAL",
    "LinearTyre",
    "MagicFormula",
    "MagicFormulaLoadCoefficients",
    "axle_tyre",
    "magic_formula_for_load",
    "magic_formula_law",
    "teaching_tyre",
]


def _result(values: np.ndarray) -> np.ndarray:
    return values[()]  # a 0-d result becomes a NumPy scalar


# --------------------------------------------------------------------------- linear


@dataclass(frozen=True)
class LinearTyre:
    """Linear tyre: Fy = C_alpha * alpha (N, with alpha in rad), for small slip angles.

    >>> float(LinearTyre(80e3).force(0.01))
    800.0
    """

    cornering_stiffness: float  # C_alpha, N/rad

    def __post_init__(self) -> None:
        as_number(self.cornering_stiffness, "cornering_stiffness", positive=True, unit=" N/rad")

    def force(self, alpha: float | np.ndarray) -> np.ndarray:
        """Lateral force in N for slip angle(s) ``alpha`` in rad."""
        return _result(self.cornering_stiffness * np.asarray(alpha, dtype=float))

    def law(self, alpha: sp.Expr) -> sp.Expr:
        """The force as a SymPy expression of ``alpha`` (a symbol or an expression)."""
        return sp.Float(self.cornering_stiffness) * alpha


# --------------------------------------------------------------------------- Magic Formula


def magic_formula_law(alpha: sp.Expr, B, C, D, E) -> sp.Expr:
    """D sin(C atan(B alpha - E (B alpha - atan(B alpha)))) with SymPy atan and sin.

    B, C, D, E may be numbers or SymPy symbols.

    >>> a = sp.Symbol("alpha")
    >>> sp.diff(magic_formula_law(a, *sp.symbols("B C D E")), a).subs(a, 0)
    B*C*D
    """
    x = B * alpha
    return D * sp.sin(C * sp.atan(x - E * (x - sp.atan(x))))


@dataclass(frozen=True)
class MagicFormula:
    """Pacejka's Magic Formula for the lateral force, with alpha in rad and the force in N.

    Fy = D sin(C atan(B alpha - E (B alpha - atan(B alpha)))): B the stiffness factor
    (1/rad), C the shape factor, D the peak value (N), E the curvature factor. Odd in alpha;
    slope B C D at zero. Requires B, C, D > 0 and E <= 1 (Pacejka's condition; for E > 1
    the force eventually turns back and changes sign). For C > 2 the force also changes
    sign at large slip, which a lateral characteristic should not do.

    >>> mf = MagicFormula(B=10.0, C=1.3, D=4000.0, E=0.5)
    >>> mf.cornering_stiffness, mf.peak_force
    (52000.0, 4000.0)
    >>> round(float(mf.force(mf.peak_slip_angle())), 6)
    4000.0
    """

    B: float
    C: float
    D: float
    E: float = 0.0

    def __post_init__(self) -> None:
        for name in "BCD":
            as_number(getattr(self, name), name, positive=True)
        if as_number(self.E, "E") > 1.0:
            raise ParameterError(f"E must be <= 1, got {self.E!r}")

    def _argument(self, x: np.ndarray) -> np.ndarray:
        """(1 - E) x + E atan(x), x = B alpha: the atan argument; odd and increasing."""
        return x - self.E * (x - np.arctan(x))

    def force(self, alpha: float | np.ndarray) -> np.ndarray:
        """Lateral force in N for slip angle(s) ``alpha`` in rad (vectorised)."""
        x = self.B * np.asarray(alpha, dtype=float)
        return _result(self.D * np.sin(self.C * np.arctan(self._argument(x))))

    def law(self, alpha: sp.Expr) -> sp.Expr:
        """The same formula as a SymPy expression of ``alpha``, coefficients as Floats.

        >>> a = sp.Symbol("alpha")
        >>> MagicFormula(10.0, 1.3, 4000.0, 0.5).law(a).subs(a, 0)
        0
        """
        return magic_formula_law(alpha, *(sp.Float(getattr(self, n)) for n in "BCDE"))

    @property
    def cornering_stiffness(self) -> float:
        """Slope at zero slip, B C D, in N/rad."""
        return self.B * self.C * self.D

    @property
    def peak_force(self) -> float:
        """The largest force: D when C > 1 (reached at :meth:`peak_slip_angle`).

        For C <= 1 the force rises monotonically and the supremum is the asymptote
        :meth:`saturation_force`, never reached.
        """
        return self.D if self.C > 1.0 else self.saturation_force()

    def peak_slip_angle(self) -> float:
        """Slip angle (rad) of the peak force D, where C atan(phi(B alpha)) = pi/2.

        phi(x) = (1 - E) x + E atan(x) increases from 0, so the peak is at the one root of
        phi(x) = tan(pi/(2C)): x = tan(pi/(2C)) when E = 0, otherwise found by
        ``scipy.optimize.brentq``. There is no finite peak (``inf``) when C <= 1, nor when
        E = 1 and tan(pi/(2C)) >= pi/2 (phi never gets there).

        >>> round(MagicFormula(B=10.0, C=1.5, D=1.0).peak_slip_angle(), 12)   # tan(pi/3)/10
        0.173205080757
        """
        if self.C <= 1.0:
            return math.inf
        target = math.tan(math.pi / (2.0 * self.C))
        if self.E == 0.0:
            return target / self.B
        if self.E == 1.0 and target >= math.pi / 2:
            return math.inf
        high = 1.0
        while self._argument(high) < target:
            high *= 2.0
        root = optimize.brentq(lambda x: self._argument(x) - target, 0.0, high, xtol=1e-14)
        return root / self.B

    def saturation_force(self) -> float:
        """Limit of the force as alpha -> infinity.

        For E < 1 the atan argument grows without bound and the force tends to
        D sin(C pi/2); for E = 1 the argument tends to pi/2 and the force to
        D sin(C atan(pi/2)).

        >>> round(MagicFormula(10.0, 1.5, 1000.0, 0.0).saturation_force(), 6)   # D sin(3 pi/4)
        707.106781
        """
        limit = math.pi / 2 if self.E < 1.0 else math.atan(math.pi / 2)
        return self.D * math.sin(self.C * limit)

    def scaled(self, friction_factor: float, keep_cornering_stiffness: bool = True):
        """The same tyre on a road of ``friction_factor`` times the grip (D -> factor D).

        With ``keep_cornering_stiffness`` B is divided by the factor, so B C D (the
        small-slip behaviour) is unchanged, as with Pacejka's friction scaling factor
        lambda_mu; otherwise B stays and the whole curve scales.

        >>> wet = MagicFormula(10.0, 1.3, 4000.0, 0.5).scaled(0.5)
        >>> wet.D, wet.cornering_stiffness
        (2000.0, 52000.0)
        """
        factor = as_number(friction_factor, "friction_factor", positive=True)
        b = self.B / factor if keep_cornering_stiffness else self.B
        return replace(self, B=b, D=self.D * factor)


# --------------------------------------------------------------------------- load dependence


@dataclass(frozen=True)
class MagicFormulaLoadCoefficients:
    """Load-dependent Magic Formula coefficients, in the units of the original papers.

    With Fz in kN, slip angles in degrees and forces in N:
    C = a0, D = a1 Fz^2 + a2 Fz, BCD = a3 sin(a4 atan(a5 Fz)) (N/deg), B = BCD/(C D),
    E = a6 Fz^2 + a7 Fz + a8.
    """

    a0: float
    a1: float
    a2: float
    a3: float
    a4: float
    a5: float
    a6: float
    a7: float
    a8: float
    source: str = ""

    def load_of_peak_stiffness(self) -> float:
        """The load (N) of the largest cornering stiffness, where a4 atan(a5 Fz) = pi/2."""
        if self.a4 <= 1.0:
            return math.inf
        return math.tan(math.pi / (2.0 * self.a4)) / self.a5 * 1000.0


#: Lateral-force coefficients of Bakker, Nyborg & Pacejka (1987), "Tyre modelling for use in
#: vehicle dynamics studies", SAE paper 870421 (a passenger-car tyre, zero camber; the camber
#: and shift terms are left out). The numbers are the set reproduced in textbooks from that
#: paper (e.g. Wong, Theory of Ground Vehicles, the table of Magic Formula coefficients) and
#: in several public implementations, which agree on every digit; the 1987 paper itself was
#: not available to check. Note the form BCD = a3 sin(a4 atan(a5 Fz)): the later
#: a3 sin(2 atan(Fz/a4)) form (Bakker, Pacejka & Lidner 1989) uses other numbers.
#: The cornering stiffness peaks at Fz = tan(pi/(2 a4))/a5 = 5.6 kN.
BAKKER_1987_LATERAL = MagicFormulaLoadCoefficients(
    a0=1.30,
    a1=-22.1,
    a2=1011.0,
    a3=1078.0,
    a4=1.82,
    a5=0.208,
    a6=0.000,
    a7=-0.354,
    a8=0.707,
    source="Bakker, Nyborg & Pacejka (1987), SAE 870421, lateral force",
)


def magic_formula_for_load(
    Fz: float, coefficients: MagicFormulaLoadCoefficients = BAKKER_1987_LATERAL
) -> MagicFormula:
    """The :class:`MagicFormula` (alpha in rad, force in N) of one tyre under load ``Fz`` (N).

    The coefficients are evaluated with Fz in kN; the stiffness factor is converted from
    1/deg to 1/rad (B_rad = B_deg 180/pi); C, D (N) and E carry over unchanged.

    >>> mf = magic_formula_for_load(4000.0)
    >>> round(mf.D, 1), round(mf.E, 3)
    (3690.4, -0.709)
    """
    load = as_number(Fz, "Fz", positive=True, unit=" N") / 1000.0
    c = coefficients
    d = c.a1 * load**2 + c.a2 * load
    if d <= 0.0:
        raise ParameterError(
            f"Fz = {Fz:g} N is outside the range of {c.source or 'the coefficients'} "
            f"(peak force D = {d:g} N)"
        )
    stiffness_per_degree = c.a3 * math.sin(c.a4 * math.atan(c.a5 * load))
    b_per_degree = stiffness_per_degree / (c.a0 * d)
    e = c.a6 * load**2 + c.a7 * load + c.a8
    return MagicFormula(B=b_per_degree * 180.0 / math.pi, C=c.a0, D=d, E=e)


#: A simple set for exercises: the Bakker et al. (1987) tyre at 4 kN, rounded and made
#: proportional to the load: friction coefficient mu = D/Fz = 0.9, cornering coefficient
#: C_alpha/Fz = 15 per rad, shape factor C = 1.3, curvature E = -0.7.
TEACHING_LATERAL = {"mu": 0.9, "cornering_coefficient": 15.0, "C": 1.3, "E": -0.7}


def teaching_tyre(
    Fz: float,
    mu: float = TEACHING_LATERAL["mu"],
    cornering_coefficient: float = TEACHING_LATERAL["cornering_coefficient"],
    C: float = TEACHING_LATERAL["C"],
    E: float = TEACHING_LATERAL["E"],
) -> MagicFormula:
    """A load-proportional Magic Formula: D = mu Fz and B C D = cornering_coefficient Fz.

    >>> t = teaching_tyre(4000.0)
    >>> t.D, round(t.cornering_stiffness)
    (3600.0, 60000)
    """
    load = as_number(Fz, "Fz", positive=True, unit=" N")
    mu = as_number(mu, "mu", positive=True)
    k = as_number(cornering_coefficient, "cornering_coefficient", positive=True, unit=" 1/rad")
    C = as_number(C, "C", positive=True)
    return MagicFormula(B=k / (C * mu), C=C, D=mu * load, E=E)


def axle_tyre(
    axle_load: float,
    tyres: int = 2,
    coefficients: MagicFormulaLoadCoefficients | None = BAKKER_1987_LATERAL,
) -> MagicFormula:
    """The tyres of one axle as a single characteristic, for the single-track model.

    Each of the ``tyres`` carries axle_load/tyres; their forces add, so the axle has the
    per-tyre B, C, E and ``tyres`` times its D. With ``coefficients=None`` the tyre is
    :func:`teaching_tyre`.

    >>> axle, one = axle_tyre(8000.0), magic_formula_for_load(4000.0)
    >>> math.isclose(axle.cornering_stiffness, 2 * one.cornering_stiffness)
    True
    """
    if isinstance(tyres, bool) or not isinstance(tyres, (int, np.integer)) or tyres < 1:
        raise ParameterError(f"tyres must be a positive integer, got {tyres!r}")
    per_tyre = as_number(axle_load, "axle_load", positive=True, unit=" N") / tyres
    if coefficients is None:
        single = teaching_tyre(per_tyre)
    else:
        single = magic_formula_for_load(per_tyre, coefficients)
    return replace(single, D=single.D * tyres)
