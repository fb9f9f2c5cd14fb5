"""The paper's own numbers, in one place.

Delavoipière et al., Langmuir 34 (2018) 9617, doi:10.1021/acs.langmuir.8b01466.
Every value here is quoted from the paper (section or figure given), in SI
units. The claims table, the tests and the default configuration's comments
compare against these; nothing in the library computes with them.
"""

from __future__ import annotations

#: Set-up (Materials and methods): sphere radius [m], swollen film thickness [m].
R = 25.9e-3
E0 = 3.1e-6
#: Normal loads of the friction and indentation experiments [N] (Fig. 2, Fig. S1).
LOADS = (0.05, 0.2, 0.6)
#: Loads at which cavitation was looked for [N] (Fig. 3).
CAVITATION_LOADS = (0.7, 1.0)
#: Oedometric modulus and its uncertainty [Pa] (Appendix A, from δ∞).
E_TILDE = 43e6
E_TILDE_SE = 4e6
#: κ = permeability / viscosity [m⁴ N⁻¹ s⁻¹]: the range the paper gives.
KAPPA_RANGE = (5e-18, 6e-18)
#: Mid value used as the default synthetic truth.
KAPPA = 5.5e-18
#: Poroelastic times from the indentation fits at 50, 200, 600 mN [s] (Appendix A).
TAU = (9.1, 25.3, 39.8)
#: Velocities of the friction peaks at 50, 200, 600 mN [m/s] (Fig. 2).
V_PEAK = (0.04e-3, 0.03e-3, 0.015e-3)
#: Sliding velocity range [m/s] (Fig. 2).
VELOCITY_RANGE = (1e-6, 1e-3)
#: Asymmetry of the computed contact at Pe = 50 (Appendix B).
ZETA_AT_PE50 = 0.56
#: Incompressible-layer bound on a/a0 at 50, 200, 600 mN (Discussion, after Perriot).
A_OVER_A0_INCOMPRESSIBLE = (0.60, 0.55, 0.50)
#: Exponents of Ft(v) below and above the peak (Fig. 2) and of Ft/Fn(Pe) (Fig. 6).
FT_EXPONENT_LOW, FT_EXPONENT_HIGH = 0.25, -0.6
FT_EXPONENT_SE = 0.05
FRICTION_PE_EXPONENT = 0.5
#: Threshold velocities of cavitation at the cavitation loads [m/s] (Results, before Fig. 3).
CAVITATION_ONSET_V = (0.1e-3, 0.05e-3)
#: Dry thickness [m] and swelling ratio of the film (Synthesis of gel films).
DRY_THICKNESS = 1.65e-6
SWELLING_RATIO = 1.9
#: Water content at the onset of PDMA's glass transition (Friction set-up, from ref. 21).
WATER_CONTENT_GLASS = 0.2
#: Poisson ratio of the drained network (Appendix A) and the μ, λ [Pa] printed with it.
NU = 0.45
MU_LAMBDA = (1e6, 10e6)
#: EHL estimate (Results): gap h0 [m] and the lift it gives [N], "5 orders of magnitude" below Fn.
EHL_GAP = 100e-9
EHL_LIFT = 1e-7
EHL_ORDERS_BELOW_FN = 5
#: Upper bound of the contact frequency v/a [Hz] (Results, on viscoelasticity).
CONTACT_FREQUENCY_MAX = 10.0
#: Minimum measured asymmetry ζ (Discussion) and the Ft/Fn at Pe = 1 (Discussion, Eq. friction:force).
ZETA_MIN_MEASURED = 0.7
FRICTION_RATIO_AT_PE1 = 0.5
#: Decades of Pe spanned by the friction data (Discussion, on the exponent 1/2).
PE_DECADES = 1.5
#: Péclet numbers of the computed contacts of Fig. 7 (Discussion).
PE_FIG7 = (1.0, 30.0)
#: E* ≈ Ẽ/3 (Discussion, before Eq. shear_stress_Pe).
E_STAR_OVER_E_TILDE = 1.0 / 3.0
#: Energy per unit crack area G_poro: "on the order of 1 J m⁻¹" (Discussion), value and the printed unit
#: as exponents of (kg, m, s).
G_PORO_ORDER = 1.0
G_PORO_UNIT_PRINTED = (1, 1, -2)

#: The set-up and material above as keyword arguments of `Material` and `static_scales`.
MATERIAL = dict(R=R, e0=E0, E_tilde=E_TILDE, kappa=KAPPA)
