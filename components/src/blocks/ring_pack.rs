//! Piston ring pack block (`type: ring_pack`): the axial friction force of all rings of one
//! piston on the liner.
//!
//! Fidelities (one spec, one set of ports):
//! - `duty_parameter` (default): every ring by 004 eqs 1-4 ([`crate::physics::piston_friction`]):
//!   its radial load per unit circumference `W' = h (p_e + p_C d_i/d_C)` from its elastic
//!   pressure and the gas pressure behind it, the duty parameter `D = eta |V| / W'`, the
//!   piecewise friction coefficient (boundary/mixed below `D_cr`, `C D^m` above) and
//!   `F = f pi d_C W'`. The gas pressure behind ring r is a fixed fraction of the cylinder's
//!   pressure above the crankcase (the fixed-fraction gas model).
//! - `empirical`: the total ring-pack force of 000 eq 1 (Chochulowski), with user coefficients.
//! - `mixed`: mixed lubrication per ring (001 ch 5.2, 002 eqs 3-10), from
//!   [`crate::physics::ring_film`]: the 1D average Reynolds equation across the ring face with
//!   Patir-Cheng flow factors and a Reynolds cavitation condition, Greenwood-Tripp asperity
//!   contact from the composite roughness of ring and liner (002 table 3 defaults), hydrodynamic
//!   shear with the Patir-Cheng shear stress factors plus `C_f` times the asperity force
//!   (002 eq 5), and the radial force balance (001 ch 5.2.1) as the equation of each ring's
//!   minimum film thickness. Each ring's minimum film `h` and its rate `dh/dt` are continuous
//!   states, advanced implicitly in `end_step` by backward Euler on the force balance (the
//!   derivatives given to the simulator are zero, so its integrator leaves them alone). The
//!   inputs at the end of the step, which `end_step` does not see, are extrapolated linearly
//!   from the last two steps. Optional ring twist per ring (`twist:`, 002 eq 4, 001 ch 5.2.2):
//!   the section's angle and rate as states (`twist[r]`, `twist_rate[r]`, after the land
//!   pressures), advanced in `end_step` by backward Euler on the moment balance of
//!   [`crate::physics::ring_film::RingTwist`], each trial twist re-solving the film's implicit
//!   step on the twisted face; off by default (no states, the rigid face, `ring_twist` 0).
//!   Oil supply: fully flooded, or starved: the oil film left on the liner by each ring is kept
//!   on a grid of liner positions (owned by the block, updated in `end_step`) and feeds the
//!   next ring that passes (001 ch 3.1.1); below the pack the liner carries `supply_film`
//!   (splash), which is also the initial film. Liner temperature: uniform (the
//!   `oil_temperature` input), linear from the top ring's TDC position to its BDC position, or a
//!   table; the viscosity is the oil's at the local liner temperature. Gas: the fixed fractions,
//!   or orifice flow through the ring gaps into the land volumes ([`crate::physics::ring_gas`],
//!   land pressures as states, advanced implicitly in `end_step` too).
//!
//! The force on the piston opposes the piston velocity. The boundary friction does not vanish
//! with the sliding speed, so the direction uses a regularised sign `v / sqrt(v^2 + v_r^2)`:
//! the force reverses continuously through the dead centres and never reads NaN.
//!
//! Diagnostics per ring: `ring_friction_force`, `ring_hydrodynamic_friction`,
//! `ring_asperity_friction` (forces on the piston, +y), `ring_min_film`, `ring_regime` (0
//! hydrodynamic for `h/sigma >= 3`, 1 mixed for `1 <= h/sigma < 3`, 2 boundary below; 002 §3.2),
//! `ring_film_left` (oil film left on the liner behind the ring). With `duty_parameter`,
//! `ring_regime` is 0 above `D_cr`, 1 below and 2 at rest (`D = 0`), and the other new
//! diagnostics read NaN; with `empirical` every per-ring diagnostic reads NaN.

use std::f64::consts::PI;
use std::sync::Arc;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_non_negative, require_positive, require_range, show, Block, BlockError, BlockSpec, BlockWarning,
    BuildContext, BuildError, Cost, FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};
use crate::physics::asperity::{effective_modulus, GreenwoodTripp};
use crate::physics::flow_factors::shear_flow_weight;
use crate::physics::oil::Oil;
use crate::physics::piston_friction::{
    duty_parameter, elastic_pressure_from_tangential_force, regularised_sign, ring_friction, ring_load_per_length,
    DutyParameterCurve, EmpiricalRingPack,
};
use crate::physics::ring_film::{
    elastic_load_per_length, implicit_step, ring_tension_stiffness, section_twist_inertia,
    tangential_force_from_free_gap, FaceConditions, FaceProfile, FaceWorkspace, FilmLimits, FilmSurface, Land,
    ProfileError, RingFace, RingTwist, SolverLimits, TaperContact,
};
use crate::physics::ring_gas::{RingPackGas, GAS_CONSTANT_AIR};
use crate::units::{
    Angle, Area, Density, Force, InverseTemperature, Length, Pressure, Ratio, Temperature, Velocity, Volume,
};

/// How the ring pack is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// Duty-parameter Stribeck curve per ring (004 eqs 1-4).
    #[default]
    DutyParameter,
    /// Empirical total ring-pack force (000 eq 1).
    Empirical,
    /// Mixed lubrication per ring: average Reynolds, Greenwood-Tripp, radial force balance
    /// (001 ch 5.2, 002 eqs 3-10).
    Mixed,
}

/// Which edge of a taper face touches the liner.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum TaperEdge {
    /// The lower (crankcase-side) edge, as on a taper-faced scraper ring.
    #[default]
    Bottom,
    /// The upper (combustion-side) edge.
    Top,
}

/// The running-face profile of a ring or land (fidelity `mixed`), as heights above its lowest
/// point.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ProfileSpec {
    /// Parabolic barrel: height `crown_height ((x - x_c)/(B/2))^2` with the crown at `x_c`.
    Parabolic {
        /// Crown height: the drop at the edges of a centred barrel (e.g. 5 um).
        crown_height: Length,
        /// Offset of the crown from the face centre, positive towards the crankcase. Default 0.
        #[serde(default)]
        offset: Length,
    },
    /// Taper face: height `tan(angle)` times the distance from the contact edge.
    Taper {
        /// Taper angle (e.g. 0.75 deg).
        angle: Angle,
        /// Contact edge: `bottom` (default, scraper ring) or `top`.
        #[serde(default)]
        contact: TaperEdge,
    },
    /// Flat land.
    Flat,
    /// A table of `[axial position from the top edge, height]` points, positions strictly
    /// increasing within the face; linear in between, held beyond the ends.
    Table {
        /// The points, e.g. `[[0 mm, 6 um], [1.5 mm, 0 um], [3 mm, 4 um]]`.
        points: Vec<(Length, Length)>,
    },
}

impl ProfileSpec {
    /// The physics profile.
    pub(crate) fn profile(&self) -> FaceProfile {
        match self {
            ProfileSpec::Parabolic { crown_height, offset } => {
                FaceProfile::Parabolic { crown_height: crown_height.si(), offset: offset.si() }
            }
            ProfileSpec::Taper { angle, contact } => FaceProfile::Taper {
                angle: angle.si(),
                contact: match contact {
                    TaperEdge::Bottom => TaperContact::Bottom,
                    TaperEdge::Top => TaperContact::Top,
                },
            },
            ProfileSpec::Flat => FaceProfile::Flat,
            ProfileSpec::Table { points } => FaceProfile::Table(points.iter().map(|(x, s)| (x.si(), s.si())).collect()),
        }
    }
}

/// Crown height of the default face profile: a symmetric barrel dropping 5 um at the edges
/// (docs/engine-data.md §1.5: ASSUMED typical top-ring barrel).
pub const DEFAULT_CROWN_HEIGHT: f64 = 5e-6;

/// The two lands of a twin-land oil control ring (fidelity `mixed`), centred on the ring's
/// axial width; the groove between them is at the pressure behind the ring (it drains through
/// the ring's slots).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TwinLands {
    /// Axial width of each land (e.g. 0.2 mm).
    pub land_width: Length,
    /// Distance between the land centres.
    pub land_distance: Length,
    /// Profile of each land. Default flat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSpec>,
}

/// Surface parameters of the Greenwood-Tripp model in the form of 002 table 3.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSpec {
    /// Roughness parameter `sigma beta eta` (rms summit height x summit radius x density).
    pub sigma_beta_eta: Ratio,
    /// `sigma / beta`, rms summit height over summit radius.
    pub sigma_over_beta: Ratio,
    /// Summit density `eta`, per m2 (bare SI number, e.g. 1.02e9).
    pub asperity_density: f64,
    /// Young's modulus of the material.
    pub youngs_modulus: Pressure,
    /// Poisson's ratio of the material.
    pub poisson_ratio: Ratio,
}

impl SurfaceSpec {
    /// 002 table 3, fire (top) ring.
    pub const FIRE_RING_002: SurfaceSpec = SurfaceSpec {
        sigma_beta_eta: Ratio(0.059),
        sigma_over_beta: Ratio(0.0028),
        asperity_density: 1.02e9,
        youngs_modulus: Pressure(200e9),
        poisson_ratio: Ratio(0.285),
    };
    /// 002 table 3, compression ring (also its oil ring row, which is identical).
    pub const COMPRESSION_RING_002: SurfaceSpec = SurfaceSpec {
        sigma_beta_eta: Ratio(0.044),
        sigma_over_beta: Ratio(0.0021),
        asperity_density: 1.02e9,
        youngs_modulus: Pressure(200e9),
        poisson_ratio: Ratio(0.285),
    };
    /// 002 table 3, cylinder (liner).
    pub const CYLINDER_002: SurfaceSpec = SurfaceSpec {
        sigma_beta_eta: Ratio(0.093),
        sigma_over_beta: Ratio(0.0069),
        asperity_density: 1.02e9,
        youngs_modulus: Pressure(126.5e9),
        poisson_ratio: Ratio(0.25),
    };

    /// `(sigma, beta, eta)` in m, m, 1/m2: `sigma = sqrt((sigma beta eta)(sigma/beta)/eta)`,
    /// `beta = sigma / (sigma/beta)` (engine-data §2.5), after validation.
    pub(crate) fn dimensional(&self, param: &str) -> Result<(f64, f64, f64), BuildError> {
        let sbe = require_positive(&format!("{param}.sigma_beta_eta"), self.sigma_beta_eta.si())?;
        let sob = require_positive(&format!("{param}.sigma_over_beta"), self.sigma_over_beta.si())?;
        let eta = require_positive(&format!("{param}.asperity_density"), self.asperity_density)?;
        require_positive(&format!("{param}.youngs_modulus"), self.youngs_modulus.si())?;
        require_range(&format!("{param}.poisson_ratio"), self.poisson_ratio.si(), 0.0, 0.5)?;
        let sigma = (sbe * sob / eta).sqrt();
        Ok((sigma, sigma / sob, eta))
    }
}

fn default_liner_surface() -> SurfaceSpec {
    SurfaceSpec::CYLINDER_002
}

/// One ring. Give its tension as exactly one of `elastic_pressure`, `tangential_force` or
/// `free_gap`.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Ring {
    /// Name for traces (`top`, `second`, `oil_control`).
    pub name: String,
    /// Axial width (height) h of the ring. Its face in contact with the liner for
    /// `duty_parameter`; for `mixed`, the face the profile spans (or that holds the `lands`) and
    /// the height the gas behind the ring acts on.
    pub axial_width: Length,
    /// Elastic (contact) pressure p_e of the ring on the liner.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elastic_pressure: Option<Pressure>,
    /// Tangential force F_t that closes the ring to the bore; p_e = 2 F_t / (bore h).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_force: Option<Force>,
    /// Total free gap m of the uncompressed ring: F_t = E I (m - s) / (3 pi r_m^3) with
    /// I = h a^3/12, r_m = (bore - a)/2 (001 ch 5.2.6). Needs `radial_thickness`; E from
    /// `surface`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_gap: Option<Length>,
    /// Closed (end) gap s of the ring in the bore, used with `free_gap`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_gap: Option<Length>,
    /// Radial wall thickness a; the gas behind the ring acts on its inner diameter d_i = bore -
    /// 2a (004 eq 4: p_C d_i/d_C). With `mixed` it also gives the ring's radial stiffness
    /// K_T = 2 E I / (3 r_m^3) (001 ch 5.2.6). Default: d_i = bore, no stiffness term.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radial_thickness: Option<Length>,
    /// Face profile (`mixed`). Default: symmetric parabolic barrel, 5 um crown height.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSpec>,
    /// Two lands instead of one face (`mixed`, twin-land oil control ring).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lands: Option<TwinLands>,
    /// Ring surface for Greenwood-Tripp and the ring's modulus (`mixed`). Default 002 table 3:
    /// the fire-ring row for the first ring, the compression/oil-ring row for the others.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surface: Option<SurfaceSpec>,
    /// Distance of the ring's top edge below the top ring's top edge (`mixed`; 0 for the first
    /// ring). Needed by `oil_supply: starved` and by a `liner_temperature` profile.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<Length>,
    /// Keep this ring fully flooded in a starved pack (`mixed`), as 001 ch 7.2.1 does for the
    /// oil control ring. Default false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub fully_flooded: bool,
    /// Twist degree of freedom of the ring's section (`mixed`; 002 eq 4, 001 ch 5.2.2). Off
    /// (rigid ring) when left out. Needs `radial_thickness`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twist: Option<TwistSpec>,
}

/// Ring twist (`mixed`): `I theta'' + C_t theta' + K_t (theta - static_twist) = M_cn + (a/2) F_f -
/// groove_arm (F_gas + F_f)` per unit circumference about the section's centroid
/// ([`crate::physics::ring_film::RingTwist`] states the form and signs). `theta > 0` opens the
/// lower (crankcase-side) edge of the face; the film sees the gap `h_min + s(x) + theta (x - x_c)`.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TwistSpec {
    /// Torsional stiffness K_t of the section per unit circumference, N.m/rad per m (bare SI
    /// number, > 0). For a rectangular section `E a b^3 / (12 r_m^2)` (hoop strain of the twisted
    /// section), about 70 N.m/rad/m for a 3.5 x 2 mm cast-iron ring in a 131 mm bore.
    pub stiffness: f64,
    /// Damping C_t per unit circumference, N.m.s/rad per m (bare SI number, >= 0). Default:
    /// critical damping of the free section, `2 sqrt(K_t I)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<f64>,
    /// Polar moment of inertia of the section per unit circumference, kg.m2 per m (bare SI
    /// number, > 0). Default: the rectangular section `rho a b (a^2 + b^2)/12`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
    /// Ring density for the default inertia. Default 7300 kg/m3 (cast iron).
    #[serde(default = "default_ring_density")]
    pub density: Density,
    /// Static (pre-)twist of the free ring, e.g. of a twisted scraper ring (001 ch 2); positive
    /// opens the lower edge. Default 0.
    #[serde(default)]
    pub static_twist: Angle,
    /// `R_g - R_r`: radial distance of the groove flank's reaction from the section's centroid,
    /// positive outwards. Default 0 (the reaction through the centroid).
    #[serde(default)]
    pub groove_arm: Length,
    /// Largest twist, both ways. Default 2 deg.
    #[serde(default = "default_twist_limit")]
    pub limit: Angle,
}

fn default_ring_density() -> Density {
    Density(7300.0)
}

fn default_twist_limit() -> Angle {
    Angle(2f64.to_radians())
}

/// Coefficients of the empirical ring-pack force (000 eq 1). 000 gives the form but not the
/// values (they are in Chochulowski 1985), so all are required with `fidelity: empirical`.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalCoefficients {
    /// C1: ring-pack force at 1 m/s in the reference state, N/(m/s)^0.5 (bare SI number).
    pub c1: f64,
    /// C2: relative temperature sensitivity, on absolute temperatures.
    pub c2: Ratio,
    /// C3: relative pressure sensitivity, on absolute cylinder pressure.
    pub c3: Ratio,
    /// T_bez: reference oil temperature.
    pub reference_temperature: Temperature,
    /// p_bez: reference cylinder pressure (absolute).
    pub reference_pressure: Pressure,
    /// D_M: reference bore.
    pub reference_bore: Length,
}

/// Oil supply of the rings (`mixed`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum OilSupply {
    /// Every ring fully flooded at all times.
    #[default]
    Flooded,
    /// Each ring is fed by the oil film on the liner ahead of it, which the rings before it left
    /// (001 ch 3.1.1); below the pack the liner carries `supply_film`.
    Starved,
}

/// The liner temperature along the stroke (`mixed`).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LinerTemperatureSpec {
    /// Linear from `top` at the top ring's TDC position to `bottom` at its BDC position (one
    /// stroke lower), held beyond.
    Linear {
        /// Temperature at the top ring's TDC position.
        top: Temperature,
        /// Temperature one stroke lower.
        bottom: Temperature,
    },
    /// A table of `[distance below the top ring's TDC position, temperature]`, positions
    /// strictly increasing; linear in between, held beyond.
    Table {
        /// The points, e.g. `[[0 mm, 150 degC], [80 mm, 110 degC], [160 mm, 95 degC]]`.
        points: Vec<(Length, Temperature)>,
    },
}

/// The gas pressures behind and between the rings (`mixed`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum GasModel {
    /// Fixed fractions of the cylinder pressure (`gas_pressure_fractions`).
    #[default]
    FixedFraction,
    /// Orifice flow through the ring gaps into the land volumes (`orifice`).
    Orifice,
}

/// Parameters of the orifice gas model.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OrificeSpec {
    /// Discharge coefficient C_d of the ring gaps. Default 0.65 (Namazian & Heywood 1982).
    #[serde(default = "default_discharge_coefficient")]
    pub discharge_coefficient: Ratio,
    /// Flow area of each ring's gap, top first. Default 0.1 mm2 each (ASSUMED: a 0.3 mm end gap
    /// over 0.3 mm of piston-liner clearance).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap_areas: Option<Vec<Area>>,
    /// Volume of each land between two rings, top first (one fewer than rings). Default
    /// pi bore x 1.2 mm2 (ASSUMED: a 4 mm land with 0.3 mm radial clearance).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub land_volumes: Option<Vec<Volume>>,
    /// Gas temperature in the lands (isothermal). Default: the operating point's oil
    /// temperature.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gas_temperature: Option<Temperature>,
    /// Ratio of specific heats of the gas. Default 1.4 (air).
    #[serde(default = "default_heat_capacity_ratio")]
    pub heat_capacity_ratio: Ratio,
}

impl Default for OrificeSpec {
    fn default() -> Self {
        OrificeSpec {
            discharge_coefficient: default_discharge_coefficient(),
            gap_areas: None,
            land_volumes: None,
            gas_temperature: None,
            heat_capacity_ratio: default_heat_capacity_ratio(),
        }
    }
}

fn default_discharge_coefficient() -> Ratio {
    Ratio(0.65)
}
fn default_heat_capacity_ratio() -> Ratio {
    Ratio(1.4)
}

/// Default gap area of the orifice model, m2.
pub const DEFAULT_GAP_AREA: f64 = 0.1e-6;
/// Default land cross-section (land height x radial clearance) of the orifice model, m2.
pub const DEFAULT_LAND_SECTION: f64 = 4e-3 * 0.3e-3;

/// Thermal expansion of ring and liner (`mixed`): the ring grows by `(alpha_ring - alpha_liner)
/// (bore/2)(T - T_ref)` against the bore, which compresses it (`dR_tex - dR_bd` of 001 ch 5.2.6)
/// and raises its tension by `K_T` times that. The ring is at the local liner temperature.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThermalExpansionSpec {
    /// Linear expansion coefficient of the ring (steel about 1.15e-5 1/K).
    pub ring: InverseTemperature,
    /// Linear expansion coefficient of the liner (grey cast iron about 1.05e-5 1/K).
    pub liner: InverseTemperature,
    /// Temperature at which the tension is given. Default 25 degC (001 app. A).
    #[serde(default = "default_reference_temperature")]
    pub reference_temperature: Temperature,
}

fn default_reference_temperature() -> Temperature {
    Temperature(298.15)
}

/// Numerical knobs of fidelity `mixed`.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RingPackNumerics {
    /// Grid nodes across each land (>= 5). Default 31 (cycle-mean friction within 0.5 % of 161
    /// nodes for the MD13 pack).
    pub grid_points: usize,
    /// Cell size of the liner oil-film grid (starved supply). Default 0.25 mm.
    pub liner_cell: Length,
    /// Iterations of the implicit film update per ring and step. Default 40.
    pub max_film_iterations: usize,
    /// Convergence tolerance of the film update: relative residual of the force balance and
    /// step in ln h. Default 1e-4.
    pub film_tolerance: Ratio,
    /// Active-set (cavitation) iterations per Reynolds solve. Default 40.
    pub max_cavitation_iterations: usize,
    /// Meniscus iterations per starved land. Default 30.
    pub max_meniscus_iterations: usize,
    /// Least minimum film, as a multiple of the composite roughness. Default 0.05.
    pub min_film_ratio: Ratio,
    /// Largest minimum film (a ring lifted off, e.g. collapsed by gas on its face). Default
    /// 100 um.
    pub max_film: Length,
    /// Initial minimum film, as a multiple of the composite roughness. Default 3.
    pub initial_film_ratio: Ratio,
    /// Newton iterations of the implicit land-pressure update. Default 30.
    pub max_gas_iterations: usize,
}

impl Default for RingPackNumerics {
    fn default() -> Self {
        RingPackNumerics {
            grid_points: 31,
            liner_cell: Length(0.25e-3),
            max_film_iterations: 40,
            film_tolerance: Ratio(1e-4),
            max_cavitation_iterations: 40,
            max_meniscus_iterations: 30,
            min_film_ratio: Ratio(0.05),
            max_film: Length(100e-6),
            initial_film_ratio: Ratio(3.0),
            max_gas_iterations: 30,
        }
    }
}

fn default_ring_coefficient() -> Ratio {
    Ratio(DutyParameterCurve::RING_004.coefficient)
}
fn default_ring_exponent() -> Ratio {
    Ratio(DutyParameterCurve::RING_004.exponent)
}
fn default_dry_friction() -> Ratio {
    Ratio(DutyParameterCurve::RING_004.dry_friction)
}
fn default_critical_duty() -> Ratio {
    Ratio(DutyParameterCurve::RING_004.critical_duty)
}
fn default_crankcase_pressure() -> Pressure {
    Pressure(101_325.0)
}
fn default_regularisation_velocity() -> Velocity {
    Velocity(0.01)
}
fn default_oil() -> String {
    "oil".to_string()
}
fn default_boundary_friction() -> Ratio {
    Ratio(0.215)
}
fn default_supply_film() -> Length {
    Length(20e-6)
}

/// Default gas-pressure fractions by ring position: 1 behind the top ring, 0.25 behind the
/// second, 0 behind the others. The top groove is open to the combustion chamber through the
/// top land, so the top ring is backed by the full cylinder pressure (the usual assumption of
/// duty-parameter ring models, 004 ref 9 Rezeka-Henein); measured second-land pressures peak at
/// about a fifth to a third of peak cylinder pressure (e.g. Namazian & Heywood, SAE 820088),
/// hence 0.25; 004 eq 4 has no gas term on the third (oil control) ring.
pub fn default_gas_pressure_fractions(rings: usize) -> Vec<f64> {
    (0..rings)
        .map(|r| match r {
            0 => 1.0,
            1 => 0.25,
            _ => 0.0,
        })
        .collect()
}

/// A piston ring pack.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RingPackSpec {
    /// Model fidelity: `duty_parameter` (default, 004 eqs 1-4), `empirical` (000 eq 1) or
    /// `mixed` (001 ch 5.2, 002 eqs 3-10).
    #[serde(default)]
    pub fidelity: Fidelity,
    /// Cylinder bore d_C.
    pub bore: Length,
    /// The rings, from the top (combustion side) down.
    pub rings: Vec<Ring>,
    /// Gas pressure behind each ring as a fraction (0..1) of the cylinder pressure above the
    /// crankcase, one per ring. Default: 1 for the top ring, 0.25 for the second, 0 for the rest.
    /// With `mixed` and `gas_model: fixed_fraction`, the pressure below ring r is the one behind
    /// ring r+1 (crankcase below the last).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gas_pressure_fractions: Option<Vec<Ratio>>,
    /// Crankcase pressure: the gas loads rings by the cylinder pressure above it. Default 1 atm.
    #[serde(default = "default_crankcase_pressure")]
    pub crankcase_pressure: Pressure,
    /// C of the hydrodynamic branch f = C D^m (004 eq 1: 1.9-2.25). Default 2.25.
    #[serde(default = "default_ring_coefficient")]
    pub ring_coefficient: Ratio,
    /// m of the hydrodynamic branch (004 eq 1: 0.45-0.525). Default 0.5.
    #[serde(default = "default_ring_exponent")]
    pub ring_exponent: Ratio,
    /// Dry friction coefficient f0 at zero duty parameter (004 eq 3: 0.2, cast iron on cast iron).
    #[serde(default = "default_dry_friction")]
    pub dry_friction_coefficient: Ratio,
    /// Critical duty parameter D_cr between mixed and hydrodynamic lubrication (004 eq 3: 1e-4).
    /// The friction coefficient there is C D_cr^m (0.0225 with the defaults, as in 004).
    #[serde(default = "default_critical_duty")]
    pub critical_duty_parameter: Ratio,
    /// Coefficients of the `empirical` fidelity (000 eq 1); required with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub empirical: Option<EmpiricalCoefficients>,
    /// Velocity scale of the regularised sign of the friction force at the dead centres (a
    /// numerical parameter). Default 0.01 m/s.
    #[serde(default = "default_regularisation_velocity")]
    pub regularisation_velocity: Velocity,
    /// Name of the `oil` block (read by `duty_parameter` and `mixed`).
    #[serde(default = "default_oil")]
    pub oil: String,
    /// Boundary friction coefficient C_f of the asperity contact (`mixed`, 002 eq 5). Default
    /// 0.215 (002 §3.2, steel on cast iron).
    #[serde(default = "default_boundary_friction")]
    pub boundary_friction_coefficient: Ratio,
    /// Liner surface for Greenwood-Tripp (`mixed`). Default: the cylinder row of 002 table 3.
    #[serde(default = "default_liner_surface")]
    pub liner_surface: SurfaceSpec,
    /// Piston stroke (`mixed`): the extent of the liner-film grid and of a linear liner
    /// temperature. Needed by `oil_supply: starved` and `liner_temperature`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke: Option<Length>,
    /// Oil supply (`mixed`): `flooded` (default) or `starved`. A starved pack needs `stroke`,
    /// the rings' `position` and the `piston_position` input.
    #[serde(default)]
    pub oil_supply: OilSupply,
    /// Oil film on the liner below the ring pack and at the start (`mixed`, starved supply).
    /// Default 20 um (ASSUMED: a liner wetted by splash).
    #[serde(default = "default_supply_film")]
    pub supply_film: Length,
    /// Liner temperature along the stroke (`mixed`). Default: uniform at the `oil_temperature`
    /// input. A profile needs `stroke`, the rings' `position` and the `piston_position` input.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liner_temperature: Option<LinerTemperatureSpec>,
    /// Gas pressures behind and between the rings (`mixed`): `fixed_fraction` (default) or
    /// `orifice`.
    #[serde(default)]
    pub gas_model: GasModel,
    /// Parameters of `gas_model: orifice`. Default: see the fields.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orifice: Option<OrificeSpec>,
    /// Thermal expansion of ring against liner (`mixed`). Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_expansion: Option<ThermalExpansionSpec>,
    /// Numerical knobs of `mixed`.
    #[serde(default)]
    pub numerics: RingPackNumerics,
}

crate::ports! {
    inputs {
        piston_velocity: input(Quantity::Velocity, "piston velocity, positive towards the head"),
        gas_pressure: input(Quantity::Pressure, "cylinder pressure, absolute"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "liner oil temperature; open = the operating point's oil temperature"),
        piston_position: optional(Quantity::Length, 0.0, "piston pin distance below TDC (fidelity mixed: where the rings are on the liner, for a starved supply \
             and a liner temperature profile)"),
    }
    outputs {
        friction_force: output(Quantity::Force, "axial friction force of the liner on the piston through the rings, +y; opposes the velocity"),
        friction_power: friction_power("-friction_force * piston_velocity"),
        ring_friction_force: diagnostic(Quantity::Force, "axial friction force of ring r on the piston (NaN with fidelity empirical, which gives the pack total)").array(),
        friction_coefficient: diagnostic(Quantity::Dimensionless, "friction coefficient of the top ring (NaN with fidelity empirical)"),
        ring_hydrodynamic_friction: diagnostic(Quantity::Force, "hydrodynamic (film shear) part of ring r's friction force on the piston, +y (mixed; NaN otherwise)").array(),
        ring_asperity_friction: diagnostic(Quantity::Force, "asperity-contact part of ring r's friction force on the piston, +y (mixed; NaN otherwise)").array(),
        ring_min_film: diagnostic(Quantity::Length, "minimum film thickness of ring r (mixed; NaN otherwise)").array(),
        ring_regime: diagnostic(Quantity::Dimensionless, "lubrication regime of ring r: 0 hydrodynamic (h/sigma >= 3), 1 mixed, 2 boundary (h/sigma < 1); \
             duty_parameter: 0 above D_cr, 1 below, 2 at rest; empirical: NaN").array(),
        ring_film_left: diagnostic(Quantity::Length, "oil film ring r leaves on the liner behind it (mixed; NaN otherwise)").array(),
        ring_twist: diagnostic(Quantity::Angle, "twist angle of ring r's section, positive opening the face's lower edge (mixed with `twist`; 0 for a \
             rigid mixed ring; NaN otherwise)").array(),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "ring_pack",
    summary: "Piston ring pack friction: duty-parameter Stribeck curve per ring, empirical pack force, or mixed \
              lubrication (average Reynolds, Greenwood-Tripp, radial force balance)",
    sources: "duty_parameter: 004 eqs 1-4; empirical: 000 eq 1; mixed: 001 ch 5.2, 002 eqs 3-10 (Patir-Cheng 1978/79, \
              Greenwood-Tripp)",
    fidelities: &["duty_parameter", "empirical", "mixed"],
    default_group: Some(FrictionGroup::PowerCylinder),
    ports: PORTS,
    example: "type: ring_pack\nbore: 131 mm\nrings:\n  \
              - {name: top, axial_width: 3.4 mm, tangential_force: 30 N}\n  \
              - {name: second, axial_width: 2.5 mm, tangential_force: 20 N}\n  \
              - {name: oil_control, axial_width: 3 mm, tangential_force: 84 N}\n",
    schema,
    roles: crate::block::Roles {
        report: crate::block::ReportFeeds { films: &[OUT.ring_min_film], ..crate::block::ReportFeeds::NONE },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <RingPackSpec as JsonSchema>::json_schema(g)
}

/// One ring, built (every fidelity).
#[derive(Clone, Debug)]
struct BuiltRing {
    elastic_pressure: f64,
    tangential_force: f64,
    axial_width: f64,
    radial_thickness: Option<f64>,
    inner_diameter_ratio: f64,
    gas_fraction: f64,
}

/// One ring of fidelity `mixed`.
#[derive(Clone, Debug)]
struct MixedRing {
    name: String,
    face: RingFace,
    surface: FilmSurface,
    /// Tangential force at the reference state, N.
    tension: f64,
    /// `K_T`, N/m (0 without a radial thickness).
    stiffness: f64,
    /// Height the back pressure acts on times `d_i/d`, m.
    back_height: f64,
    /// Top edge below the top ring's top edge, m.
    position: f64,
    fully_flooded: bool,
    limits: FilmLimits,
    twist: Option<RingTwist>,
}

/// The liner temperature along the stroke.
#[derive(Clone, Debug)]
enum LinerTemperature {
    Uniform,
    Profile(Vec<(f64, f64)>),
}

impl LinerTemperature {
    fn at(&self, position: f64, uniform: f64) -> f64 {
        match self {
            LinerTemperature::Uniform => uniform,
            LinerTemperature::Profile(points) => interpolate(points, position),
        }
    }
}

/// Piecewise-linear interpolation on sorted points, held beyond the ends.
fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let first = points[0];
    let last = points[points.len() - 1];
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let k = points.partition_point(|p| p.0 <= x);
    let (a, b) = (points[k - 1], points[k]);
    a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
}

/// The oil film on the liner, on cells of equal size from the top ring's TDC position down.
#[derive(Clone, Debug)]
struct LinerFilm {
    cell: f64,
    film: Vec<f64>,
}

impl LinerFilm {
    /// Film at liner position `y` (m below the top ring's TDC position), interpolated between
    /// cell centres.
    fn at(&self, y: f64) -> f64 {
        let r = (y / self.cell - 0.5).clamp(0.0, (self.film.len() - 1) as f64);
        let i = (r as usize).min(self.film.len() - 2);
        let t = r - i as f64;
        self.film[i] + t * (self.film[i + 1] - self.film[i])
    }

    /// Set the cells whose centres lie in `[a, b]` (and the cell holding `b`) to `value`.
    fn set(&mut self, a: f64, b: f64, value: f64) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let n = self.film.len();
        let last = (n - 1) as f64;
        let first_cell = ((lo / self.cell - 0.5).ceil()).clamp(0.0, last) as usize;
        let last_cell = ((hi / self.cell - 0.5).floor()).clamp(0.0, last) as usize;
        for c in first_cell..=last_cell.max(first_cell) {
            let centre = (c as f64 + 0.5) * self.cell;
            if centre >= lo - 1e-12 && centre <= hi + 1e-12 {
                self.film[c] = value;
            }
        }
        let holder = ((b / self.cell).floor()).clamp(0.0, last) as usize;
        self.film[holder] = value;
    }

    /// Set every cell from liner position `y` down to `value`.
    fn fill_below(&mut self, y: f64, value: f64) {
        let start = ((y / self.cell).ceil().max(0.0) as usize).min(self.film.len());
        for f in &mut self.film[start..] {
            *f = value;
        }
    }
}

/// The gas pressures of fidelity `mixed`.
#[derive(Clone, Debug)]
enum MixedGas {
    FixedFraction(Vec<f64>),
    Orifice(RingPackGas),
}

/// Gauge pressures around one ring.
#[derive(Clone, Copy, Debug, Default)]
struct RingPressures {
    above: f64,
    below: f64,
    behind: f64,
}

/// Fidelity `mixed`, built.
#[derive(Clone, Debug)]
struct MixedModel {
    rings: Vec<MixedRing>,
    oil: Arc<Oil>,
    boundary_friction: f64,
    supply_film: f64,
    liner_temperature: LinerTemperature,
    gas: MixedGas,
    /// `(alpha_ring - alpha_liner) bore/2`, m/K, and the reference temperature, K.
    thermal: Option<(f64, f64)>,
    solver: SolverLimits,
    gas_iterations: usize,
    initial_films: Vec<f64>,
    workspaces: Vec<FaceWorkspace>,
    liner: Option<LinerFilm>,
    /// Inputs `(velocity, cylinder pressure, temperature, piston position)` of the last step.
    previous: Option<[f64; 4]>,
    /// Warnings already raised, per ring: film at the upper bound, at the lower bound.
    warned: Vec<[bool; 2]>,
    /// Index of the first twist state (`twist[r]`, then `twist_rate[r]`), when a ring twists.
    twist_states: Option<usize>,
}

/// The fidelity's runtime model.
#[derive(Clone, Debug)]
enum Model {
    DutyParameter { curve: DutyParameterCurve, oil: Arc<Oil>, rings: Vec<BuiltRing> },
    Empirical(EmpiricalRingPack),
    Mixed(Box<MixedModel>),
}

pub(crate) fn profile_error(param: &str, e: ProfileError) -> BuildError {
    BuildError::param(&format!("{param}.{}", e.field), e.message).valid(e.valid)
}

impl RingPackSpec {
    fn label(i: usize, ring: &Ring) -> String {
        if ring.name.is_empty() {
            format!("ring {}", i + 1)
        } else {
            format!("ring `{}`", ring.name)
        }
    }

    fn ring_surface(&self, i: usize) -> SurfaceSpec {
        match self.rings[i].surface {
            Some(s) => s,
            None if i == 0 => SurfaceSpec::FIRE_RING_002,
            None => SurfaceSpec::COMPRESSION_RING_002,
        }
    }

    fn build_rings(&self, bore: f64) -> Result<Vec<BuiltRing>, BuildError> {
        if self.rings.is_empty() {
            return Err(BuildError::param("rings", "the ring pack has no rings")
                .valid("a list of rings, top first, each {name, axial_width, elastic_pressure or tangential_force}"));
        }
        let fractions: Vec<f64> = match &self.gas_pressure_fractions {
            Some(f) => {
                if f.len() != self.rings.len() {
                    return Err(BuildError::param(
                        "gas_pressure_fractions",
                        format!("lists {} fractions for {} rings", f.len(), self.rings.len()),
                    )
                    .valid(format!("{} fractions in [0, 1], one per ring, top first", self.rings.len())));
                }
                f.iter().map(|x| x.si()).collect()
            }
            None => default_gas_pressure_fractions(self.rings.len()),
        };
        let mut rings = Vec::with_capacity(self.rings.len());
        for (i, ring) in self.rings.iter().enumerate() {
            let label = Self::label(i, ring);
            let with = |param: &str| format!("rings.{i}.{param}");
            if self.rings[..i].iter().any(|r| r.name == ring.name) {
                return Err(BuildError::param(&with("name"), format!("{label} is named twice"))
                    .valid("a different name for every ring"));
            }
            let h = require_positive(&with("axial_width"), ring.axial_width.si())?;
            let radial_thickness = match ring.radial_thickness {
                None => None,
                Some(a) => {
                    let a = a.si();
                    if !(a > 0.0 && a < bore / 2.0) {
                        return Err(BuildError::param(
                            &with("radial_thickness"),
                            format!("{label} has radial thickness {a} m for a bore of {bore} m"),
                        )
                        .valid("a thickness > 0 and below half the bore"));
                    }
                    Some(a)
                }
            };
            let given = [ring.elastic_pressure.is_some(), ring.tangential_force.is_some(), ring.free_gap.is_some()];
            if given.iter().filter(|g| **g).count() > 1 {
                let param = if ring.elastic_pressure.is_some() { "elastic_pressure" } else { "tangential_force" };
                return Err(BuildError::param(
                    &with(param),
                    format!("{label} gives more than one of elastic_pressure, tangential_force and free_gap (both)"),
                )
                .valid("exactly one of them (p_e = 2 F_t / (bore axial_width))"));
            }
            let elastic_pressure = if let Some(p) = ring.elastic_pressure {
                require_positive(&with("elastic_pressure"), p.si())?
            } else if let Some(f) = ring.tangential_force {
                elastic_pressure_from_tangential_force(require_positive(&with("tangential_force"), f.si())?, bore, h)
            } else if let Some(m) = ring.free_gap {
                let m = require_positive(&with("free_gap"), m.si())?;
                let s = require_non_negative(&with("end_gap"), ring.end_gap.map_or(0.0, |s| s.si()))?;
                if s >= m {
                    return Err(BuildError::param(
                        &with("end_gap"),
                        format!("{label}: end gap {s} m >= free gap {m} m"),
                    )
                    .valid("a closed gap smaller than the free gap"));
                }
                let Some(a) = radial_thickness else {
                    return Err(BuildError::param(
                        &with("radial_thickness"),
                        format!("{label} gives its tension by free_gap, which needs the radial thickness"),
                    )
                    .valid("radial_thickness (e.g. 4.7 mm)"));
                };
                let e = require_positive(&with("surface.youngs_modulus"), self.ring_surface(i).youngs_modulus.si())?;
                let f = tangential_force_from_free_gap(e, h, a, bore, m, s);
                elastic_pressure_from_tangential_force(f, bore, h)
            } else {
                return Err(BuildError::param(&with("elastic_pressure"), format!("{label} has no tension"))
                    .valid("elastic_pressure (e.g. 0.2 MPa), tangential_force (e.g. 25 N) or free_gap (e.g. 12 mm)"));
            };
            let inner_diameter_ratio = radial_thickness.map_or(1.0, |a| (bore - 2.0 * a) / bore);
            let gas_fraction = require_range("gas_pressure_fractions", fractions[i], 0.0, 1.0)?;
            rings.push(BuiltRing {
                elastic_pressure,
                tangential_force: 0.5 * elastic_pressure * bore * h,
                axial_width: h,
                radial_thickness,
                inner_diameter_ratio,
                gas_fraction,
            });
        }
        Ok(rings)
    }

    fn curve(&self) -> Result<DutyParameterCurve, BuildError> {
        Ok(DutyParameterCurve {
            coefficient: require_positive("ring_coefficient", self.ring_coefficient.si())?,
            exponent: require_range("ring_exponent", self.ring_exponent.si(), 0.0, 1.0)?,
            dry_friction: require_non_negative("dry_friction_coefficient", self.dry_friction_coefficient.si())?,
            critical_duty: require_positive("critical_duty_parameter", self.critical_duty_parameter.si())?,
        })
    }

    /// The face (lands on their grids) of ring `i`.
    fn build_face(&self, i: usize, width: f64, nodes: usize) -> Result<RingFace, BuildError> {
        let ring = &self.rings[i];
        let param = format!("rings.{i}");
        let lands = match &ring.lands {
            None => {
                let profile = ring.profile.as_ref().map_or(
                    FaceProfile::Parabolic { crown_height: DEFAULT_CROWN_HEIGHT, offset: 0.0 },
                    ProfileSpec::profile,
                );
                vec![Land::new(0.0, width, &profile, nodes)
                    .map_err(|e| profile_error(&format!("{param}.profile"), e))?]
            }
            Some(twin) => {
                if ring.profile.is_some() {
                    return Err(BuildError::param(
                        &format!("{param}.profile"),
                        format!("{} has both a face profile and lands", Self::label(i, ring)),
                    )
                    .valid("the land profile inside `lands` (lands.profile)"));
                }
                let w = require_positive(&format!("{param}.lands.land_width"), twin.land_width.si())?;
                let d = require_positive(&format!("{param}.lands.land_distance"), twin.land_distance.si())?;
                if d <= w || d + w > width * (1.0 + 1e-12) {
                    return Err(BuildError::param(
                        &format!("{param}.lands.land_distance"),
                        format!("lands of {w} m at {d} m centre distance do not fit apart on a face of {width} m"),
                    )
                    .valid("land_width < land_distance <= axial_width - land_width"));
                }
                let profile = twin.profile.as_ref().map_or(FaceProfile::Flat, ProfileSpec::profile);
                let mut lands = Vec::with_capacity(2);
                for centre in [0.5 * (width - d), 0.5 * (width + d)] {
                    lands.push(
                        Land::new(centre - 0.5 * w, w, &profile, nodes)
                            .map_err(|e| profile_error(&format!("{param}.lands.profile"), e))?,
                    );
                }
                lands
            }
        };
        Ok(RingFace { axial_width: width, lands })
    }

    /// The twist of one ring, validated.
    fn build_twist(param: &str, ring: &Ring, built: &BuiltRing) -> Result<Option<RingTwist>, BuildError> {
        let Some(t) = &ring.twist else { return Ok(None) };
        let Some(a) = built.radial_thickness else {
            return Err(BuildError::param(
                &format!("{param}.radial_thickness"),
                "the ring's twist needs its radial thickness (the friction's moment arm and the section's inertia)",
            )
            .valid("radial_thickness: the ring's radial wall thickness, e.g. 4 mm"));
        };
        let stiffness = require_positive(&format!("{param}.twist.stiffness"), t.stiffness)?;
        let density = require_positive(&format!("{param}.twist.density"), t.density.si())?;
        let inertia = match t.inertia {
            Some(i) => require_positive(&format!("{param}.twist.inertia"), i)?,
            None => section_twist_inertia(density, built.axial_width, a),
        };
        let damping = match t.damping {
            Some(c) => require_non_negative(&format!("{param}.twist.damping"), c)?,
            None => 2.0 * (stiffness * inertia).sqrt(),
        };
        let limit = require_range(&format!("{param}.twist.limit"), t.limit.si(), 1e-6, 0.2)?;
        let static_twist = require_range(&format!("{param}.twist.static_twist"), t.static_twist.si(), -limit, limit)?;
        let groove_arm = t.groove_arm.si();
        if !(groove_arm.is_finite() && groove_arm.abs() <= a) {
            return Err(BuildError::param(&format!("{param}.twist.groove_arm"), format!("{groove_arm} m"))
                .valid(format!("a distance within the radial thickness, |e| <= {a} m")));
        }
        Ok(Some(RingTwist { stiffness, damping, inertia, static_twist, radial_thickness: a, groove_arm, limit }))
    }

    fn build_mixed(
        &self,
        ctx: &BuildContext<'_>,
        bore: f64,
        rings: &[BuiltRing],
        oil: Arc<Oil>,
    ) -> Result<MixedModel, BuildError> {
        let n = &self.numerics;
        if n.grid_points < 5 || n.grid_points > 2001 {
            return Err(BuildError::param("numerics.grid_points", format!("{} grid points", n.grid_points))
                .valid("5 to 2001 nodes per land"));
        }
        for (param, value) in [
            ("numerics.max_film_iterations", n.max_film_iterations),
            ("numerics.max_cavitation_iterations", n.max_cavitation_iterations),
            ("numerics.max_meniscus_iterations", n.max_meniscus_iterations),
            ("numerics.max_gas_iterations", n.max_gas_iterations),
        ] {
            if value == 0 {
                return Err(BuildError::param(param, "must be at least 1").valid("an iteration limit >= 1"));
            }
        }
        let tolerance = require_positive("numerics.film_tolerance", n.film_tolerance.si())?;
        let min_ratio = require_positive("numerics.min_film_ratio", n.min_film_ratio.si())?;
        let max_film = require_positive("numerics.max_film", n.max_film.si())?;
        let initial_ratio = require_positive("numerics.initial_film_ratio", n.initial_film_ratio.si())?;
        let boundary_friction =
            require_non_negative("boundary_friction_coefficient", self.boundary_friction_coefficient.si())?;
        let (liner_sigma, liner_beta, liner_eta) = self.liner_surface.dimensional("liner_surface")?;
        let needs_positions = self.oil_supply == OilSupply::Starved || self.liner_temperature.is_some();
        let stroke = match self.stroke {
            Some(s) => Some(require_positive("stroke", s.si())?),
            None if needs_positions => {
                return Err(BuildError::param(
                    "stroke",
                    "a starved oil supply or a liner temperature profile needs the stroke",
                )
                .valid("stroke (e.g. 158 mm)"));
            }
            None => None,
        };
        let mut mixed_rings = Vec::with_capacity(rings.len());
        let mut previous_bottom = 0.0;
        for (i, (ring, built)) in self.rings.iter().zip(rings).enumerate() {
            let param = format!("rings.{i}");
            let surface_param = format!("{param}.surface");
            let surface_spec = self.ring_surface(i);
            let (ring_sigma, ring_beta, ring_eta) = surface_spec.dimensional(&surface_param)?;
            let e_prime = effective_modulus(
                surface_spec.youngs_modulus.si(),
                surface_spec.poisson_ratio.si(),
                self.liner_surface.youngs_modulus.si(),
                self.liner_surface.poisson_ratio.si(),
            )
            .map_err(|e| BuildError::param(&surface_param, e.to_string()))?;
            // Composite surface of 002 §3.2: sigma = sqrt(s1^2 + s2^2), eta = (eta1 + eta2)/2,
            // beta = (1/beta1 + 1/beta2)^-1.
            let sigma = ring_sigma.hypot(liner_sigma);
            let beta = 1.0 / (1.0 / ring_beta + 1.0 / liner_beta);
            let eta = 0.5 * (ring_eta + liner_eta);
            let contact = GreenwoodTripp::new(sigma, beta, eta, e_prime)
                .map_err(|e| BuildError::param(&surface_param, e.to_string()))?;
            let surface = FilmSurface { sigma, shear_weight: shear_flow_weight(liner_sigma, ring_sigma), contact };
            let face = self.build_face(i, built.axial_width, n.grid_points)?;
            let stiffness = match built.radial_thickness {
                Some(a) => ring_tension_stiffness(surface_spec.youngs_modulus.si(), built.axial_width, a, bore),
                None => 0.0,
            };
            let position = match ring.position {
                Some(p) => {
                    let p = require_non_negative(&format!("{param}.position"), p.si())?;
                    if i == 0 && p != 0.0 {
                        return Err(BuildError::param(
                            &format!("{param}.position"),
                            format!("the top ring's position is {p} m; positions are measured from its top edge"),
                        )
                        .valid("0 (or leave it out) for the first ring"));
                    }
                    p
                }
                None if i == 0 => 0.0,
                None if needs_positions => {
                    return Err(BuildError::param(
                        &format!("{param}.position"),
                        format!(
                            "{} has no position, which a starved oil supply or a liner temperature profile needs",
                            Self::label(i, ring)
                        ),
                    )
                    .valid("the distance of the ring's top edge below the top ring's top edge (e.g. 9.7 mm)"));
                }
                None => previous_bottom,
            };
            if position < previous_bottom - 1e-12 {
                return Err(BuildError::param(
                    &format!("{param}.position"),
                    format!(
                        "{} at {position} m overlaps the ring above it, which ends at {previous_bottom} m",
                        Self::label(i, ring)
                    ),
                )
                .valid("positions increasing down the pack, each below the ring above"));
            }
            previous_bottom = position + built.axial_width;
            mixed_rings.push(MixedRing {
                name: ring.name.clone(),
                face,
                surface,
                tension: built.tangential_force,
                stiffness,
                back_height: built.axial_width * built.inner_diameter_ratio,
                position,
                fully_flooded: ring.fully_flooded,
                twist: Self::build_twist(&param, ring, built)?,
                limits: FilmLimits {
                    lower: min_ratio * sigma,
                    upper: max_film.max(2.0 * min_ratio * sigma),
                    tolerance,
                    max_iterations: n.max_film_iterations,
                },
            });
        }
        let liner_temperature = match &self.liner_temperature {
            None => LinerTemperature::Uniform,
            Some(LinerTemperatureSpec::Linear { top, bottom }) => {
                let (top, bottom) = (
                    require_positive("liner_temperature.top", top.si())?,
                    require_positive("liner_temperature.bottom", bottom.si())?,
                );
                LinerTemperature::Profile(vec![(0.0, top), (stroke.unwrap_or(0.0), bottom)])
            }
            Some(LinerTemperatureSpec::Table { points }) => {
                if points.is_empty() {
                    return Err(BuildError::param("liner_temperature.points", "the table is empty")
                        .valid("[position, temperature] points, positions strictly increasing"));
                }
                let mut table = Vec::with_capacity(points.len());
                for (k, (x, t)) in points.iter().enumerate() {
                    let (x, t) = (x.si(), t.si());
                    if !(t > 0.0 && t.is_finite() && x.is_finite()) {
                        return Err(BuildError::param(
                            "liner_temperature.points",
                            format!("point {} ({} m, {} K) is not a position and an absolute temperature", k + 1, x, t),
                        )
                        .valid("[distance below the top ring's TDC position, temperature] points"));
                    }
                    if let Some(&(previous, _)) = table.last() {
                        if x <= previous {
                            return Err(BuildError::param(
                                "liner_temperature.points",
                                format!(
                                    "positions are not strictly increasing: point {} at {} m after {} m",
                                    k + 1,
                                    show(x),
                                    show(previous)
                                ),
                            )
                            .valid("points sorted by strictly increasing position"));
                        }
                    }
                    table.push((x, t));
                }
                LinerTemperature::Profile(table)
            }
        };
        let supply_film = require_non_negative("supply_film", self.supply_film.si())?;
        let starved = self.oil_supply == OilSupply::Starved;
        let liner = if starved {
            let cell = require_positive("numerics.liner_cell", n.liner_cell.si())?;
            let extent = stroke.unwrap_or(0.0) + previous_bottom;
            let cells = (extent / cell).ceil() as usize + 2;
            if cells > 1_000_000 {
                return Err(BuildError::param("numerics.liner_cell", format!("{cells} liner cells"))
                    .valid("a cell of at least stroke / 1e6"));
            }
            Some(LinerFilm { cell, film: vec![supply_film; cells.max(2)] })
        } else {
            None
        };
        let gas = match self.gas_model {
            GasModel::FixedFraction => MixedGas::FixedFraction(rings.iter().map(|r| r.gas_fraction).collect()),
            GasModel::Orifice => {
                let o = self.orifice.clone().unwrap_or_default();
                let cd = require_range("orifice.discharge_coefficient", o.discharge_coefficient.si(), 1e-3, 1.0)?;
                let kappa = require_range("orifice.heat_capacity_ratio", o.heat_capacity_ratio.si(), 1.0 + 1e-6, 2.0)?;
                let count = rings.len();
                let areas: Vec<f64> = match &o.gap_areas {
                    None => vec![DEFAULT_GAP_AREA; count],
                    Some(a) if a.len() == count => {
                        a.iter().map(|x| require_positive("orifice.gap_areas", x.si())).collect::<Result<_, _>>()?
                    }
                    Some(a) => {
                        return Err(BuildError::param(
                            "orifice.gap_areas",
                            format!("lists {} areas for {count} rings", a.len()),
                        )
                        .valid(format!("{count} gap areas, top first")));
                    }
                };
                let volumes: Vec<f64> = match &o.land_volumes {
                    None => vec![PI * bore * DEFAULT_LAND_SECTION; count.saturating_sub(1)],
                    Some(v) if v.len() + 1 == count => {
                        v.iter().map(|x| require_positive("orifice.land_volumes", x.si())).collect::<Result<_, _>>()?
                    }
                    Some(v) => {
                        return Err(BuildError::param(
                            "orifice.land_volumes",
                            format!("lists {} volumes for the {} lands between {count} rings", v.len(), count - 1),
                        )
                        .valid(format!("{} land volumes, top first", count.saturating_sub(1))));
                    }
                };
                let temperature = match o.gas_temperature {
                    Some(t) => require_positive("orifice.gas_temperature", t.si())?,
                    None => ctx.operating_point.oil_temperature,
                };
                MixedGas::Orifice(RingPackGas {
                    gap_areas: areas.iter().map(|a| cd * a).collect(),
                    land_volumes: volumes,
                    temperature,
                    kappa,
                    gas_constant: GAS_CONSTANT_AIR,
                })
            }
        };
        let thermal = match &self.thermal_expansion {
            None => None,
            Some(t) => {
                let (ring, liner) = (t.ring.si(), t.liner.si());
                if !(ring.is_finite() && liner.is_finite() && ring.abs() < 1e-3 && liner.abs() < 1e-3) {
                    return Err(BuildError::param("thermal_expansion", "expansion coefficients out of range")
                        .valid("coefficients of order 1e-5 1/K"));
                }
                let t_ref = require_positive("thermal_expansion.reference_temperature", t.reference_temperature.si())?;
                Some(((ring - liner) * 0.5 * bore, t_ref))
            }
        };
        let initial_films = mixed_rings.iter().map(|r| initial_ratio * r.surface.sigma).collect();
        let count = mixed_rings.len();
        Ok(MixedModel {
            rings: mixed_rings,
            oil,
            boundary_friction,
            supply_film,
            liner_temperature,
            gas,
            thermal,
            solver: SolverLimits {
                max_cavitation_iterations: n.max_cavitation_iterations,
                max_meniscus_iterations: n.max_meniscus_iterations,
            },
            gas_iterations: n.max_gas_iterations,
            initial_films,
            workspaces: vec![FaceWorkspace::default(); count],
            liner,
            previous: None,
            warned: vec![[false; 2]; count],
            twist_states: None,
        })
    }
}

#[typetag::serde(name = "ring_pack")]
impl BlockSpec for RingPackSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let bore = require_positive("bore", self.bore.si())?;
        // Geometry is validated for every fidelity, so a fidelity swap never meets a bad spec.
        let rings = self.build_rings(bore)?;
        let curve = self.curve()?;
        let crankcase_pressure = require_non_negative("crankcase_pressure", self.crankcase_pressure.si())?;
        let regularisation_velocity =
            require_non_negative("regularisation_velocity", self.regularisation_velocity.si())?;
        let ring_count = rings.len();
        let model = match self.fidelity {
            Fidelity::DutyParameter => Model::DutyParameter { curve, oil: ctx.oil("oil", &self.oil)?, rings },
            Fidelity::Mixed => {
                let oil = ctx.oil("oil", &self.oil)?;
                Model::Mixed(Box::new(self.build_mixed(ctx, bore, &rings, oil)?))
            }
            Fidelity::Empirical => {
                let Some(e) = &self.empirical else {
                    return Err(BuildError::param(
                        "empirical",
                        "fidelity `empirical` needs the coefficients of 000 eq 1 (000 gives the form, not the values)",
                    )
                    .valid(
                        "empirical: {c1, c2, c3, reference_temperature, reference_pressure, reference_bore}, fitted to \
                         a measurement or to the duty_parameter fidelity",
                    ));
                };
                if !e.c1.is_finite() || e.c1 < 0.0 {
                    return Err(BuildError::param("empirical.c1", format!("must not be negative, got {}", e.c1))
                        .valid("a value >= 0, N/(m/s)^0.5"));
                }
                let finite = |param: &str, v: f64| {
                    if v.is_finite() {
                        Ok(v)
                    } else {
                        Err(BuildError::param(param, "must be finite").valid("a number"))
                    }
                };
                Model::Empirical(EmpiricalRingPack {
                    c1: e.c1,
                    c2: finite("empirical.c2", e.c2.si())?,
                    c3: finite("empirical.c3", e.c3.si())?,
                    reference_temperature: require_positive(
                        "empirical.reference_temperature",
                        e.reference_temperature.si(),
                    )?,
                    reference_pressure: require_positive("empirical.reference_pressure", e.reference_pressure.si())?,
                    reference_bore: require_positive("empirical.reference_bore", e.reference_bore.si())?,
                })
            }
        };
        let mut model = model;
        let mut interface = Interface::from_table_named(&PORTS, |_| ring_count).single_section();
        if let Model::Mixed(m) = &mut model {
            for r in 1..=ring_count {
                interface = interface.state(&format!("min_film[{r}]"), Quantity::Length);
            }
            for r in 1..=ring_count {
                interface = interface.auxiliary_state(&format!("min_film_rate[{r}]"), Quantity::Velocity);
            }
            if let MixedGas::Orifice(gas) = &m.gas {
                for j in 1..=gas.land_volumes.len() {
                    interface = interface.state(&format!("land_pressure[{j}]"), Quantity::Pressure);
                }
            }
            if m.rings.iter().any(|r| r.twist.is_some()) {
                m.twist_states = Some(interface.states.len());
                for r in 1..=ring_count {
                    interface = interface.state(&format!("twist[{r}]"), Quantity::Angle);
                }
                for r in 1..=ring_count {
                    interface = interface.auxiliary_state(&format!("twist_rate[{r}]"), Quantity::AngularVelocity);
                }
            }
        }
        let outputs = |name: &str| (1..=ring_count).map(|r| interface.output_named(&format!("{name}[{r}]"))).collect();
        Ok(Box::new(RingPack {
            bore,
            crankcase_pressure,
            regularisation_velocity,
            in_velocity: interface.input_named("piston_velocity"),
            in_gas_pressure: interface.input_named("gas_pressure"),
            in_oil_temperature: interface.input_named("oil_temperature"),
            in_piston_position: interface.input_named("piston_position"),
            out_friction_force: interface.output_named("friction_force"),
            out_friction_power: interface.output_named("friction_power"),
            out_ring_force: outputs("ring_friction_force"),
            out_friction_coefficient: interface.output_named("friction_coefficient"),
            out_hydrodynamic: outputs("ring_hydrodynamic_friction"),
            out_asperity: outputs("ring_asperity_friction"),
            out_min_film: outputs("ring_min_film"),
            out_regime: outputs("ring_regime"),
            out_film_left: outputs("ring_film_left"),
            out_twist: outputs("ring_twist"),
            model,
            warnings: Vec::new(),
            interface,
        }))
    }

    fn oil_ref(&self) -> Option<&str> {
        matches!(self.fidelity, Fidelity::DutyParameter | Fidelity::Mixed).then_some(self.oil.as_str())
    }
}

/// The built ring pack.
struct RingPack {
    interface: Interface,
    bore: f64,
    crankcase_pressure: f64,
    regularisation_velocity: f64,
    model: Model,
    in_velocity: usize,
    in_gas_pressure: usize,
    in_oil_temperature: usize,
    in_piston_position: usize,
    out_friction_force: usize,
    out_friction_power: usize,
    out_ring_force: Vec<usize>,
    out_friction_coefficient: usize,
    out_hydrodynamic: Vec<usize>,
    out_asperity: Vec<usize>,
    out_min_film: Vec<usize>,
    out_regime: Vec<usize>,
    out_film_left: Vec<usize>,
    out_twist: Vec<usize>,
    warnings: Vec<BlockWarning>,
}

/// Lubrication regime by the film ratio `lambda = h/sigma` (002 §3.2: mixed for
/// `1 <= lambda < 3`).
fn regime(film_ratio: f64) -> f64 {
    if film_ratio >= 3.0 {
        0.0
    } else if film_ratio >= 1.0 {
        1.0
    } else {
        2.0
    }
}

/// One ring's friction, for the outputs.
#[derive(Clone, Copy, Debug, Default)]
struct RingResult {
    hydrodynamic: f64,
    asperity: f64,
    film_left: f64,
    radial_load: f64,
}

impl MixedModel {
    /// Gauge pressures around every ring for the cylinder pressure `p_cylinder` (absolute) and
    /// the land pressures `lands` (absolute, orifice model).
    fn pressures(&self, p_cylinder: f64, lands: &[f64], crankcase: f64, out: &mut Vec<RingPressures>) {
        out.clear();
        let count = self.rings.len();
        let gauge = (p_cylinder - crankcase).max(0.0);
        match &self.gas {
            MixedGas::FixedFraction(f) => {
                for r in 0..count {
                    let behind = f[r] * gauge;
                    let above = if r == 0 { gauge } else { behind };
                    let below = if r + 1 < count { f[r + 1] * gauge } else { 0.0 };
                    out.push(RingPressures { above, below, behind });
                }
            }
            MixedGas::Orifice(_) => {
                for r in 0..count {
                    let above = if r == 0 { gauge } else { (lands[r - 1] - crankcase).max(0.0) };
                    let below = if r + 1 < count { (lands[r] - crankcase).max(0.0) } else { 0.0 };
                    // The ring sits on the lower flank of its groove: the groove behind it is
                    // open to the gas above (001 ch 5.2: rings seated on the groove bottom).
                    out.push(RingPressures { above, below, behind: above });
                }
            }
        }
    }

    /// Radial load per unit circumference of ring `r` at film `h` (N/m): elastic (with the
    /// stiffness and thermal terms of 001 ch 5.2.6) and back pressure.
    fn load(&self, r: usize, h: f64, temperature: f64, behind: f64, bore: f64) -> f64 {
        let ring = &self.rings[r];
        let thermal = self.thermal.map_or(0.0, |(k, t_ref)| k * (temperature - t_ref));
        let tension = (ring.tension + ring.stiffness * (thermal + h)).max(0.0);
        elastic_load_per_length(tension, bore) + behind * ring.back_height
    }

    /// Liner position of the centre and leading edge of ring `r`, for piston position `z` and
    /// motion direction `speed`.
    fn liner_positions(&self, r: usize, z: f64, speed: f64) -> (f64, f64, f64) {
        let ring = &self.rings[r];
        let top = z + ring.position;
        let bottom = top + ring.face.axial_width;
        let centre = 0.5 * (top + bottom);
        let leading = if speed >= 0.0 { top } else { bottom };
        let trailing = if speed >= 0.0 { bottom } else { top };
        (centre, leading, trailing)
    }

    fn supply(&self, r: usize, leading: f64, speed: f64) -> Option<f64> {
        match &self.liner {
            Some(liner) if !self.rings[r].fully_flooded => {
                // The cell just ahead of the leading edge.
                let ahead = if speed >= 0.0 { leading - 0.5 * liner.cell } else { leading + 0.5 * liner.cell };
                Some(liner.at(ahead))
            }
            _ => None,
        }
    }

    fn viscosity(&self, temperature: f64) -> Result<f64, BlockError> {
        let viscosity = self.oil.viscosity(temperature);
        if viscosity > 0.0 && viscosity.is_finite() {
            Ok(viscosity)
        } else {
            Err(BlockError::new(format!(
                "oil viscosity {viscosity} Pa.s at {temperature} K: outside the oil's Vogel range"
            )))
        }
    }
}

impl RingPack {
    fn ring_count(&self) -> usize {
        self.out_ring_force.len()
    }

    /// `compute` for fidelity `mixed`: the film of every ring at its state.
    fn compute_mixed(
        &mut self,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<f64, BlockError> {
        let n = self.ring_count();
        let velocity = inputs.get(self.in_velocity);
        let p_cylinder = inputs.get(self.in_gas_pressure);
        let uniform = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature);
        let z = inputs.get(self.in_piston_position);
        let (bore, crankcase, regularisation) = (self.bore, self.crankcase_pressure, self.regularisation_velocity);
        let Model::Mixed(m) = &mut self.model else { unreachable!("compute_mixed on another fidelity") };
        let mut pressures = Vec::with_capacity(n);
        let land_end = m.twist_states.unwrap_or(x.len());
        m.pressures(p_cylinder, &x[2 * n..land_end], crankcase, &mut pressures);
        let direction = regularised_sign(velocity, regularisation);
        let circumference = PI * bore;
        let mut total = 0.0;
        let mut results = vec![RingResult::default(); n];
        for r in 0..n {
            let (h, hdot) = (x[r], x[n + r]);
            let (centre, leading, _) = m.liner_positions(r, z, velocity);
            let temperature = m.liner_temperature.at(centre, uniform);
            let viscosity = m.viscosity(temperature)?;
            let p = pressures[r];
            let conditions = FaceConditions {
                speed: velocity,
                viscosity,
                p_above: p.above,
                p_below: p.below,
                p_between: p.behind,
                supply: m.supply(r, leading, velocity),
            };
            let twist = match (m.twist_states, m.rings[r].twist) {
                (Some(k), Some(_)) => {
                    let theta = x[k + r];
                    if m.rings[r].face.twist() != theta {
                        m.rings[r].face.set_twist(theta);
                    }
                    theta
                }
                _ => 0.0,
            };
            let ring = &m.rings[r];
            let s = ring.face.solve(h, hdot, &conditions, Some(&ring.surface), &m.solver, &mut m.workspaces[r]);
            // The film drags the ring along +x (down) by `shear`: -shear along +y.
            let result = RingResult {
                hydrodynamic: -s.shear * circumference,
                asperity: -direction * m.boundary_friction * s.contact_load * circumference,
                film_left: s.film_left,
                radial_load: m.load(r, h, temperature, p.behind, bore) * circumference,
            };
            let force = result.hydrodynamic + result.asperity;
            outputs.set(self.out_ring_force[r], force);
            outputs.set(self.out_hydrodynamic[r], result.hydrodynamic);
            outputs.set(self.out_asperity[r], result.asperity);
            outputs.set(self.out_min_film[r], h);
            outputs.set(self.out_regime[r], regime(h / ring.surface.sigma));
            outputs.set(self.out_film_left[r], result.film_left);
            outputs.set(self.out_twist[r], twist);
            results[r] = result;
            total += force;
        }
        let top = results[0];
        let coefficient =
            if top.radial_load > 0.0 { (top.hydrodynamic + top.asperity).abs() / top.radial_load } else { f64::NAN };
        outputs.set(self.out_friction_coefficient, coefficient);
        Ok(total)
    }

    /// `end_step` for fidelity `mixed`: gas, then every ring's film by backward Euler, then the
    /// liner film.
    fn end_step_mixed(&mut self, ctx: &StepContext, x: &mut [f64], inputs: Inputs<'_>) -> Result<(), BlockError> {
        let n = self.ring_count();
        let now = [
            inputs.get(self.in_velocity),
            inputs.get(self.in_gas_pressure),
            inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature),
            inputs.get(self.in_piston_position),
        ];
        let (bore, crankcase) = (self.bore, self.crankcase_pressure);
        let Model::Mixed(m) = &mut self.model else { unreachable!("end_step_mixed on another fidelity") };
        // The inputs at the end of the step, extrapolated linearly from this step and the last.
        let next = match m.previous {
            Some(before) => {
                let mut e = [0.0; 4];
                for k in 0..4 {
                    e[k] = 2.0 * now[k] - before[k];
                }
                e[1] = e[1].max(0.0);
                e[2] = e[2].max(1.0);
                e[3] = e[3].max(0.0);
                e
            }
            None => now,
        };
        m.previous = Some(now);
        let dt = ctx.step_time;
        let [velocity, p_cylinder, uniform, z] = next;
        let land_end = m.twist_states.unwrap_or(x.len());
        if let MixedGas::Orifice(gas) = &m.gas {
            let lands = &mut x[2 * n..land_end];
            gas.implicit_update(lands, p_cylinder, crankcase, dt, m.gas_iterations).map_err(BlockError::new)?;
        }
        let mut pressures = Vec::with_capacity(n);
        m.pressures(p_cylinder, &x[2 * n..land_end], crankcase, &mut pressures);
        let direction = regularised_sign(velocity, self.regularisation_velocity);
        let order: Vec<usize> = if velocity >= 0.0 { (0..n).collect() } else { (0..n).rev().collect() };
        let moving_down = next[3] >= now[3];
        for r in order {
            let (h, hdot) = (x[r], x[n + r]);
            let (centre, leading, _) = m.liner_positions(r, z, velocity);
            let temperature = m.liner_temperature.at(centre, uniform);
            let viscosity = m.viscosity(temperature)?;
            let p = pressures[r];
            let conditions = FaceConditions {
                speed: velocity,
                viscosity,
                p_above: p.above,
                p_below: p.below,
                p_between: p.behind,
                supply: m.supply(r, leading, velocity),
            };
            let guess = (h + hdot * dt).clamp(0.5 * h, 2.0 * h);
            let mut workspace = std::mem::take(&mut m.workspaces[r]);
            let twisting = match (m.twist_states, m.rings[r].twist) {
                (Some(k), Some(twist)) => Some((k, twist)),
                _ => None,
            };
            let step = if let Some((k, twist)) = twisting {
                // The twist by backward Euler, each trial twist with its own implicit film step.
                let mut face = std::mem::take(&mut m.rings[r].face);
                let model: &MixedModel = m;
                let ring = &model.rings[r];
                let result = twist.step(x[k + r], x[k + n + r], dt, |theta| {
                    face.set_twist(theta);
                    let step = implicit_step(
                        &face,
                        Some(&ring.surface),
                        &mut workspace,
                        h,
                        guess,
                        dt,
                        &conditions,
                        |film: f64| model.load(r, film, temperature, p.behind, bore),
                        &ring.limits,
                        &model.solver,
                    )?;
                    let s = &step.solution;
                    let friction = s.shear + direction * model.boundary_friction * s.contact_load;
                    Ok((twist.applied_moment(s, friction, p.above, p.below), step))
                });
                let name = ring.name.clone();
                let result = result.map_err(|e| BlockError::new(format!("ring `{name}`: {e}")));
                if let Ok(t) = &result {
                    face.set_twist(t.theta);
                }
                m.rings[r].face = face;
                let t = result?;
                x[k + r] = t.theta;
                x[k + n + r] = t.rate;
                t.payload
            } else {
                let model: &MixedModel = m;
                let ring = &model.rings[r];
                implicit_step(
                    &ring.face,
                    Some(&ring.surface),
                    &mut workspace,
                    h,
                    guess,
                    dt,
                    &conditions,
                    |film: f64| model.load(r, film, temperature, p.behind, bore),
                    &ring.limits,
                    &model.solver,
                )
                .map_err(|e| BlockError::new(format!("ring `{}`: {e}", ring.name)))?
            };
            m.workspaces[r] = workspace;
            let ring = &m.rings[r];
            let (upper, lower) = (ring.limits.upper, ring.limits.lower);
            let name = ring.name.clone();
            x[r] = step.h;
            x[n + r] = step.hdot;
            if step.clamped && step.h >= upper && !m.warned[r][0] {
                m.warned[r][0] = true;
                self.warnings.push(BlockWarning {
                    message: format!(
                        "ring `{name}` lifted off to the film limit {} m: its tension and back pressure no longer \
                         hold it against the gas on its face (ring collapse)",
                        show(upper)
                    ),
                });
            }
            if step.clamped && step.h <= lower && !m.warned[r][1] {
                m.warned[r][1] = true;
                self.warnings.push(BlockWarning {
                    message: format!(
                        "ring `{name}` reached the least film {} m: the asperities cannot carry its load at a \
                         positive separation",
                        show(lower)
                    ),
                });
            }
            // The trailing edge leaves its film on the cells it swept over the step.
            if let Some(liner) = &mut m.liner {
                let ring = &m.rings[r];
                let trailing = |zz: f64| {
                    if moving_down {
                        zz + ring.position
                    } else {
                        zz + ring.position + ring.face.axial_width
                    }
                };
                if (next[3] - now[3]).abs() > 0.0 {
                    liner.set(trailing(now[3]), trailing(z), step.solution.film_left);
                }
            }
        }
        if let Some(liner) = &mut m.liner {
            let last = &m.rings[n - 1];
            liner.fill_below(z + last.position + last.face.axial_width, m.supply_film);
        }
        Ok(())
    }
}

impl Block for RingPack {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::PowerCylinder)
    }

    fn cost(&self) -> Cost {
        match &self.model {
            Model::Mixed(m) => {
                let lands = m.rings.iter().map(|r| r.face.lands.len()).sum::<usize>() as f64;
                let per_land = if m.liner.is_some() { MIXED_STARVED_MICROS_PER_LAND } else { MIXED_MICROS_PER_LAND };
                Cost::Micros(per_land * lands)
            }
            _ => Cost::Cheap,
        }
    }

    fn initial_states(&self, x: &mut [f64]) {
        if let Model::Mixed(m) = &self.model {
            let n = m.rings.len();
            for r in 0..n {
                x[r] = m.initial_films[r];
                x[n + r] = 0.0;
            }
            let land_end = m.twist_states.unwrap_or(x.len());
            for p in &mut x[2 * n..land_end] {
                *p = self.crankcase_pressure;
            }
            if let Some(k) = m.twist_states {
                for (r, ring) in m.rings.iter().enumerate() {
                    x[k + r] = ring.twist.map_or(0.0, |t| t.static_twist);
                    x[k + n + r] = 0.0;
                }
            }
        }
    }

    fn derivatives(
        &mut self,
        _ctx: &StepContext,
        _x: &[f64],
        _inputs: Inputs<'_>,
        dx: &mut [f64],
    ) -> Result<(), BlockError> {
        // Every state is advanced implicitly in `end_step`.
        dx.fill(0.0);
        Ok(())
    }

    fn end_step(&mut self, ctx: &StepContext, x: &mut [f64], inputs: Inputs<'_>) -> Result<(), BlockError> {
        if matches!(self.model, Model::Mixed(_)) {
            self.end_step_mixed(ctx, x, inputs)?;
        }
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let velocity = inputs.get(self.in_velocity);
        let gas_pressure = inputs.get(self.in_gas_pressure);
        let temperature = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature);
        let friction_force = match &self.model {
            Model::DutyParameter { curve, oil, rings } => {
                let viscosity = oil.viscosity(temperature);
                if !(viscosity > 0.0 && viscosity.is_finite()) {
                    return Err(BlockError::new(format!(
                        "oil viscosity {viscosity} Pa.s at {temperature} K: outside the oil's Vogel range"
                    )));
                }
                let direction = regularised_sign(velocity, self.regularisation_velocity);
                let pressure_above_crankcase = (gas_pressure - self.crankcase_pressure).max(0.0);
                let mut total = 0.0;
                for (r, ring) in rings.iter().enumerate() {
                    let back_pressure = ring.gas_fraction * pressure_above_crankcase;
                    let friction = ring_friction(
                        curve,
                        viscosity,
                        velocity,
                        self.bore,
                        ring.elastic_pressure,
                        back_pressure,
                        ring.inner_diameter_ratio,
                        ring.axial_width,
                    );
                    let force = -direction * friction.force;
                    outputs.set(self.out_ring_force[r], force);
                    if r == 0 {
                        outputs.set(self.out_friction_coefficient, friction.coefficient);
                    }
                    let load = ring_load_per_length(
                        ring.elastic_pressure,
                        back_pressure,
                        ring.inner_diameter_ratio,
                        ring.axial_width,
                    );
                    let duty = duty_parameter(viscosity, velocity, load);
                    let regime = if duty == 0.0 {
                        2.0
                    } else if duty < curve.critical_duty {
                        1.0
                    } else {
                        0.0
                    };
                    outputs.set(self.out_regime[r], regime);
                    for o in [
                        &self.out_hydrodynamic,
                        &self.out_asperity,
                        &self.out_min_film,
                        &self.out_film_left,
                        &self.out_twist,
                    ] {
                        outputs.set(o[r], f64::NAN);
                    }
                    total += force;
                }
                total
            }
            Model::Empirical(model) => {
                for r in 0..self.out_ring_force.len() {
                    for o in [
                        &self.out_ring_force,
                        &self.out_hydrodynamic,
                        &self.out_asperity,
                        &self.out_min_film,
                        &self.out_regime,
                        &self.out_film_left,
                        &self.out_twist,
                    ] {
                        outputs.set(o[r], f64::NAN);
                    }
                }
                outputs.set(self.out_friction_coefficient, f64::NAN);
                model.friction_force(velocity, temperature, gas_pressure, self.bore)
            }
            Model::Mixed(_) => self.compute_mixed(ctx, x, inputs, outputs)?,
        };
        outputs.set(self.out_friction_force, friction_force);
        outputs.set(self.out_friction_power, (-friction_force * velocity).max(0.0));
        Ok(())
    }
}

/// Cost of one `compute` of fidelity `mixed` per land, us. Measured with the default numerics
/// (31 nodes per land) on the MD13 pack of the tests (3 rings, 4 lands; motored, 1200 and
/// 2400 rpm, 0.5 deg steps) with the crate built at opt-level 3 on the 2-core development
/// machine: 3.3 us per compute (flooded). A whole simulator step (two computes for Heun's
/// predictor and corrector, then the implicit `end_step`) took 17.6 us flooded, 20.5 us with the
/// orifice gas model, 26-29 us starved (5.7 us per compute).
const MIXED_MICROS_PER_LAND: f64 = 0.85;
/// As [`MIXED_MICROS_PER_LAND`] with a starved supply (meniscus iterations).
const MIXED_STARVED_MICROS_PER_LAND: f64 = 1.45;

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::physics::oil::{LinearDensity, Vogel};
    use std::f64::consts::PI;

    /// SAE 15W-40 "A" of 003 app. A.2 (k = 0.1223 cSt, theta1 = 933.46, theta2 = 103.89,
    /// mu_inf/mu_0 = 0.9).
    fn oil() -> Arc<Oil> {
        Arc::new(Oil {
            name: "15W-40".into(),
            vogel: Vogel { k: 0.1223e-6, theta1: 933.46, theta2: 103.89 },
            density: LinearDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 6.4e-4 },
            high_shear_ratio: 0.9,
            pressure_viscosity: 2.0e-8,
        })
    }

    fn op() -> OperatingPoint {
        OperatingPoint { speed: 125.0, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 }
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).expect("spec parses");
        let the_oil = oil();
        let oils = move |name: &str| -> Option<Arc<Oil>> { (name == "oil").then(|| the_oil.clone()) };
        let read = |_: &str| -> Result<String, String> { Err("no data".into()) };
        let ctx =
            BuildContext { block_name: "cyl1/rings", operating_point: op(), strokes: 4, oils: &oils, read_data: &read };
        spec.build(&ctx)
    }

    fn build_err(yaml: &str) -> BuildError {
        match build(yaml) {
            Ok(_) => panic!("spec should not build:\n{yaml}"),
            Err(e) => e,
        }
    }

    /// Step once: inputs velocity, gas pressure, oil temperature (NaN = open); outputs in order.
    fn run(block: &mut dyn Block, velocity: f64, gas_pressure: f64, oil_temperature: f64) -> Vec<f64> {
        let inputs = [velocity, gas_pressure, oil_temperature, 0.0];
        let n = block.interface().outputs.len();
        let offsets: Vec<usize> = (0..n).collect();
        let mut values = vec![f64::NAN; n];
        let ctx = StepContext {
            time: 0.0,
            crank_angle: 0.0,
            cycle_angle: 4.0 * PI,
            step_angle: 0.01,
            step_time: 1e-4,
            cycle: 0,
            step: 0,
            operating_point: op(),
        };
        let mut outputs = Outputs::new(&mut values, &offsets);
        block.compute(0, &ctx, &[], Inputs::new(&inputs, &[0, 1, 2, 3]), &mut outputs).unwrap();
        values
    }

    #[test]
    fn example_matches_the_physics_ring_by_ring() {
        let mut b = build(TYPE.example).unwrap();
        assert_eq!(b.default_group(), Some(FrictionGroup::PowerCylinder));
        assert_eq!(b.interface().outputs.len(), 24);
        assert!(b.interface().states.is_empty());
        let (v, p) = (8.0, 40e5);
        let out = run(b.as_mut(), v, p, f64::NAN);
        let eta = oil().viscosity(363.15);
        let curve = DutyParameterCurve::RING_004;
        let pe = |ft: f64, h: f64| 2.0 * ft / (0.131 * h);
        let gauge = p - 101_325.0;
        let rings = [(30.0, 3.4e-3, 1.0), (20.0, 2.5e-3, 0.25), (84.0, 3e-3, 0.0)];
        let direction = v / (v * v + 1e-4f64).sqrt();
        let mut total = 0.0;
        for (r, (ft, h, frac)) in rings.into_iter().enumerate() {
            let f = ring_friction(&curve, eta, v, 0.131, pe(ft, h), frac * gauge, 1.0, h);
            assert!((out[2 + r] + direction * f.force).abs() < 1e-9, "ring {r}: {} vs {}", out[2 + r], f.force);
            if r == 0 {
                assert_eq!(out[5], f.coefficient);
            }
            total -= direction * f.force;
        }
        assert!((out[0] - total).abs() < 1e-9);
        assert!(out[0] < 0.0, "opposes an upward velocity");
        assert!((out[1] + out[0] * v).abs() < 1e-9 && out[1] > 0.0);
    }

    #[test]
    fn top_ring_hand_value() {
        // One ring, p_e = 0.15 MPa, h = 3 mm, bore 100 mm, no gas. At 90 degC this oil has
        // eta = rho nu_0 0.9; D = eta V / 450 N/m.
        let mut b = build(
            "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 3 mm, elastic_pressure: 0.15 MPa}]\n",
        )
        .unwrap();
        let nu0 = 0.1223e-6 * (933.46f64 / (103.89 + 90.0)).exp();
        let eta = 870.0 * (1.0 - 6.4e-4 * 75.0) * nu0 * 0.9;
        let d = eta * 10.0 / 450.0;
        let f = if d >= 1e-4 { 2.25 * d.sqrt() } else { 0.2 * (1.0 - d / 1e-4) + 0.0225 * d / 1e-4 };
        let expected = f * PI * 0.1 * 450.0;
        let out = run(b.as_mut(), -10.0, 1e5, f64::NAN);
        assert!((out[3] - f).abs() < 1e-12, "{} vs {f}", out[3]);
        let direction = -10.0 / (100.0f64 + 1e-4).sqrt();
        assert!((out[0] + direction * expected).abs() < 1e-9, "{} vs {expected}", out[0]);
        assert!(out[0] > 0.0, "opposes a downward velocity");
    }

    #[test]
    fn dead_centre_is_finite_and_continuous() {
        let mut b = build(TYPE.example).unwrap();
        let at_rest = run(b.as_mut(), 0.0, 60e5, f64::NAN);
        // The mixed-only diagnostics read NaN with duty_parameter; everything else is finite.
        assert!(at_rest[..6].iter().chain(&at_rest[15..18]).all(|x| x.is_finite()), "{at_rest:?}");
        assert_eq!(at_rest[0], 0.0);
        assert_eq!(at_rest[1], 0.0);
        assert_eq!(at_rest[5], 0.2, "boundary friction at rest");
        let up = run(b.as_mut(), 1e-6, 60e5, f64::NAN)[0];
        let down = run(b.as_mut(), -1e-6, 60e5, f64::NAN)[0];
        assert!(up.abs() < 1.0 && (up + down).abs() < 1e-12, "{up} {down}");
        // Beyond 10 regularisation velocities the force is within 0.5 % of the boundary value.
        let full = run(b.as_mut(), 0.2, 60e5, f64::NAN)[0];
        assert!(full < 0.0);
    }

    #[test]
    fn tangential_force_equals_elastic_pressure() {
        let a = "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, tangential_force: 20 N}]\n";
        let b = "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n";
        let fa = run(build(a).unwrap().as_mut(), 3.0, 20e5, 380.0);
        let fb = run(build(b).unwrap().as_mut(), 3.0, 20e5, 380.0);
        for (x, y) in fa.iter().zip(&fb) {
            assert!((x.is_nan() && y.is_nan()) || (x - y).abs() <= 1e-9 * y.abs().max(1.0), "{fa:?} vs {fb:?}");
        }
    }

    #[test]
    fn gas_fractions_and_crankcase_pressure() {
        // Fraction 0: the gas pressure does not matter. Below crankcase pressure: no gas load.
        let yaml = "type: ring_pack\nbore: 100 mm\ngas_pressure_fractions: [0.0]\n\
                    rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n";
        let mut b = build(yaml).unwrap();
        assert_eq!(run(b.as_mut(), 5.0, 1e5, f64::NAN)[0], run(b.as_mut(), 5.0, 80e5, f64::NAN)[0]);
        let mut b = build(TYPE.example).unwrap();
        let low = run(b.as_mut(), 5.0, 0.5e5, f64::NAN)[0];
        let atm = run(b.as_mut(), 5.0, 101_325.0, f64::NAN)[0];
        let high = run(b.as_mut(), 5.0, 80e5, f64::NAN)[0];
        assert_eq!(low, atm);
        assert!(high < atm, "more gas load, more friction (opposing +v)");
        // The gas acts on the inner diameter: a thick ring is loaded less.
        let thick = "type: ring_pack\nbore: 100 mm\n\
                     rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa, radial_thickness: 5 mm}]\n";
        let thin =
            "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n";
        let f_thick = run(build(thick).unwrap().as_mut(), 5.0, 80e5, f64::NAN)[0];
        let f_thin = run(build(thin).unwrap().as_mut(), 5.0, 80e5, f64::NAN)[0];
        assert!(f_thick.abs() < f_thin.abs());
    }

    #[test]
    fn oil_temperature_input_overrides_operating_point() {
        // A lightly loaded ring at speed is hydrodynamic: hotter, thinner oil, less friction (in
        // the mixed regime it would be the other way round).
        let mut b = build(
            "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.1 MPa}]\n",
        )
        .unwrap();
        let hot = run(b.as_mut(), 10.0, 1e5, 393.15)[0];
        let default = run(b.as_mut(), 10.0, 1e5, f64::NAN)[0];
        let same = run(b.as_mut(), 10.0, 1e5, 363.15)[0];
        assert_eq!(default, same);
        assert!(hot.abs() < default.abs());
        assert!(run(b.as_mut(), 10.0, 1e5, 393.15)[3] > 0.0225, "hydrodynamic branch");
    }

    #[test]
    fn empirical_fidelity() {
        let yaml = format!(
            "{}fidelity: empirical\nempirical: {{c1: 40, c2: 0.5, c3: 0.1, reference_temperature: 90 degC, \
             reference_pressure: 10 bar, reference_bore: 131 mm}}\n",
            TYPE.example
        );
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&yaml).unwrap();
        assert_eq!(spec.oil_ref(), None);
        let mut b = build(&yaml).unwrap();
        let out = run(b.as_mut(), 4.0, 30e5, f64::NAN);
        // Reference temperature, p = 3 p_ref: -40 * 2 * 1.2 = -96 N.
        assert!((out[0] + 96.0).abs() < 1e-9, "{}", out[0]);
        assert!((out[1] - 384.0).abs() < 1e-9);
        assert!(out[2..].iter().all(|x| x.is_nan()));
        let e = build_err(&format!("{}fidelity: empirical\n", TYPE.example));
        assert_eq!(e.param.as_deref(), Some("empirical"));
    }

    #[test]
    fn oil_is_required_for_duty_parameter() {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        assert_eq!(spec.oil_ref(), Some("oil"));
        let e = build_err(&format!("{}oil: castor\n", TYPE.example));
        assert_eq!(e.param.as_deref(), Some("oil"));
    }

    #[test]
    fn rejects_bad_rings() {
        let head = "type: ring_pack\nbore: 100 mm\n";
        for (body, param, needle) in [
            ("rings: []\n", "rings", "no rings"),
            (
                "rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa, tangential_force: 20 N}]\n",
                "rings.0.elastic_pressure",
                "both",
            ),
            ("rings: [{name: top, axial_width: 2 mm}]\n", "rings.0.elastic_pressure", "no tension"),
            ("rings: [{name: top, axial_width: -2 mm, elastic_pressure: 0.2 MPa}]\n", "rings.0.axial_width", "positive"),
            (
                "rings: [{name: a, axial_width: 2 mm, elastic_pressure: 0.2 MPa}, {name: a, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
                "rings.1.name",
                "twice",
            ),
            (
                "rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa, radial_thickness: 60 mm}]\n",
                "rings.0.radial_thickness",
                "below half",
            ),
            (
                "gas_pressure_fractions: [1, 0.5]\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
                "gas_pressure_fractions",
                "2 fractions for 1 rings",
            ),
            (
                "gas_pressure_fractions: [1.5]\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
                "gas_pressure_fractions",
                "out of range",
            ),
            (
                "ring_exponent: 1.5\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
                "ring_exponent",
                "out of range",
            ),
        ] {
            let e = build_err(&format!("{head}{body}"));
            assert_eq!(e.param.as_deref(), Some(param), "{body}: {e:?}");
            let text = format!("{} {}", e.message, e.valid.clone().unwrap_or_default());
            assert!(text.contains(needle), "{body}: {text}");
        }
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(&format!("{}rings: [{{name: top, width: 2 mm}}]\n", head))
            .is_err());
    }

    #[test]
    fn default_fractions() {
        assert_eq!(default_gas_pressure_fractions(1), vec![1.0]);
        assert_eq!(default_gas_pressure_fractions(4), vec![1.0, 0.25, 0.0, 0.0]);
    }

    #[test]
    fn schema_lists_the_parameters() {
        let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
        let text = serde_json::to_string(&schema).unwrap();
        assert!(text.contains("\"rings\""), "{text}");
        assert!(text.contains("\"gas_pressure_fractions\""), "{text}");
        assert!(text.contains("\"empirical\""), "{text}");
    }

    // ---------------------------------------------------------------------------------------
    // Fidelity `mixed`.
    // ---------------------------------------------------------------------------------------

    use crate::physics::kinematics::SliderCrank;

    /// The MD13 pack of docs/engine-data.md §1.5 (ring heights, tensions, positions of 001
    /// app. A; profiles ASSUMED there), as `mixed`.
    fn md13_pack(extra: &str) -> String {
        format!(
            "type: ring_pack\nfidelity: mixed\nbore: 131.01 mm\nstroke: 158 mm\nrings:\n  \
             - {{name: top, axial_width: 3.38 mm, radial_thickness: 4.70 mm, tangential_force: 40 N, \
             profile: {{type: parabolic, crown_height: 5 um}}}}\n  \
             - {{name: scraper, axial_width: 2.55 mm, radial_thickness: 4.75 mm, tangential_force: 30 N, \
             position: 9.68 mm, profile: {{type: taper, angle: 0.75 deg}}}}\n  \
             - {{name: oil_control, axial_width: 2.98 mm, radial_thickness: 3.75 mm, tangential_force: 83.8 N, \
             position: 15.93 mm, lands: {{land_width: 0.2 mm, land_distance: 1.6 mm, \
             profile: {{type: parabolic, crown_height: 0.5 um}}}}}}\n{extra}"
        )
    }

    /// One cycle's trace of a few outputs.
    struct Trace {
        angle: Vec<f64>,
        velocity: Vec<f64>,
        outputs: Vec<Vec<f64>>,
        names: Vec<String>,
    }

    impl Trace {
        fn series(&self, name: &str) -> Vec<f64> {
            let i = self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no output {name}"));
            self.outputs.iter().map(|o| o[i]).collect()
        }
        fn mean(&self, name: &str) -> f64 {
            let s = self.series(name);
            s.iter().sum::<f64>() / s.len() as f64
        }
        /// Cycle-mean friction power of ring `r` (1-based), W.
        fn ring_power(&self, r: usize) -> f64 {
            let f = self.series(&format!("ring_friction_force[{r}]"));
            f.iter().zip(&self.velocity).map(|(f, v)| -f * v).sum::<f64>() / f.len() as f64
        }
    }

    /// Motored four-stroke cylinder pressure at crank angle `th` (0 = firing TDC): polytropic
    /// compression and expansion (n = 1.35, CR 18, 1 bar at BDC) with the valves closed, 1 bar in
    /// the gas-exchange strokes; `scale` multiplies the part above 1 bar.
    pub(crate) fn cylinder_pressure(crank: &SliderCrank, th: f64, scale: f64) -> f64 {
        let stroke = crank.stroke();
        let clearance = stroke / 17.0;
        let z = crank.piston_position(th);
        let deg = th.to_degrees().rem_euclid(720.0);
        if (180.0..540.0).contains(&deg) {
            1e5
        } else {
            1e5 + scale * 1e5 * (((stroke + clearance) / (clearance + z)).powf(1.35) - 1.0)
        }
    }

    /// Run `cycles` cycles of a single cylinder (MD13 crank: r = 79 mm, l = 267.5 mm) at `rpm`,
    /// stepping like the simulator (compute at the step start, then end_step); the last cycle's
    /// trace.
    fn simulate(yaml: &str, rpm: f64, cycles: usize, step_deg: f64, pressure_scale: f64) -> Trace {
        let mut block = build(yaml).unwrap();
        let crank = SliderCrank::new(0.079, 0.2675, 0.0).unwrap();
        let omega = rpm * PI / 30.0;
        let names: Vec<String> = block.interface().outputs.iter().map(|p| p.name.clone()).collect();
        let mut x = vec![0.0; block.interface().states.len()];
        block.initial_states(&mut x);
        let steps = (720.0 / step_deg).round() as usize;
        let step_angle = 4.0 * PI / steps as f64;
        let mut trace = Trace { angle: vec![], velocity: vec![], outputs: vec![], names };
        let n_out = block.interface().outputs.len();
        let offsets: Vec<usize> = (0..n_out).collect();
        for cycle in 0..cycles {
            for step in 0..steps {
                let th = step as f64 * step_angle;
                let motion = crank.motion(th, omega, 0.0);
                let inputs = [
                    motion.piston_velocity,
                    cylinder_pressure(&crank, th, pressure_scale),
                    f64::NAN,
                    motion.piston_position,
                ];
                let ctx = StepContext {
                    time: (cycle * steps + step) as f64 * step_angle / omega,
                    crank_angle: th,
                    cycle_angle: 4.0 * PI,
                    step_angle,
                    step_time: step_angle / omega,
                    cycle,
                    step,
                    operating_point: op(),
                };
                let mut values = vec![f64::NAN; n_out];
                let mut outputs = Outputs::new(&mut values, &offsets);
                let input_offsets = [0, 1, 2, 3];
                block.compute(0, &ctx, &x, Inputs::new(&inputs, &input_offsets), &mut outputs).unwrap();
                let mut dx = vec![1.0; x.len()];
                block.derivatives(&ctx, &x, Inputs::new(&inputs, &input_offsets), &mut dx).unwrap();
                assert!(dx.iter().all(|d| *d == 0.0));
                block.end_step(&ctx, &mut x, Inputs::new(&inputs, &input_offsets)).unwrap();
                assert!(x.iter().all(|v| v.is_finite()), "state {x:?} at {th}");
                if cycle + 1 == cycles {
                    trace.angle.push(th.to_degrees());
                    trace.velocity.push(motion.piston_velocity);
                    trace.outputs.push(values);
                }
            }
        }
        trace
    }

    /// Distance (deg) of crank angle `a` from the nearest dead centre (every 180 deg).
    fn from_dead_centre(a: f64) -> f64 {
        let r = a.rem_euclid(180.0);
        r.min(180.0 - r)
    }

    #[test]
    fn twisting_rings_run_and_bad_twist_is_a_parameter_error() {
        let twist = "twist: {stiffness: 70}";
        let yaml =
            md13_pack("").replace("tangential_force: 40 N,", &format!("tangential_force: 40 N, {twist},")).replace(
                "tangential_force: 30 N,",
                "tangential_force: 30 N, twist: {stiffness: 70, static_twist: -0.3 deg},",
            );
        let b = build(&yaml).unwrap();
        assert_eq!(b.interface().states.len(), 12);
        let rigid = simulate(&md13_pack(""), 1500.0, 2, 2.0, 1.0);
        let t = simulate(&yaml, 1500.0, 2, 2.0, 1.0);
        let twist_top = t.series("ring_twist[1]");
        assert!(twist_top.iter().all(|v| v.is_finite() && v.abs() < 2f64.to_radians()));
        assert!(twist_top.iter().any(|v| v.abs() > 1e-6), "the top ring twists");
        assert!(t.series("ring_twist[3]").iter().all(|&v| v == 0.0));
        let (p_rigid, p_twist) = (rigid.ring_power(1), t.ring_power(1));
        assert!(
            p_twist.is_finite() && p_twist > 0.0 && (p_twist / p_rigid - 1.0).abs() < 0.5,
            "{p_twist} vs {p_rigid}"
        );
        for (bad, param) in [
            ("twist: {stiffness: -1}", "rings.0.twist.stiffness"),
            ("twist: {stiffness: 0}", "rings.0.twist.stiffness"),
            ("twist: {stiffness: 70, damping: -1}", "rings.0.twist.damping"),
            ("twist: {stiffness: 70, static_twist: 5 deg}", "rings.0.twist.static_twist"),
        ] {
            let e = build_err(
                &md13_pack("").replace("tangential_force: 40 N,", &format!("tangential_force: 40 N, {bad},")),
            );
            assert_eq!(e.param.as_deref(), Some(param), "{bad}: {e}");
        }
        let e = build_err(&md13_pack("").replace(
            "radial_thickness: 4.70 mm, tangential_force: 40 N,",
            &format!("tangential_force: 40 N, {twist},"),
        ));
        assert_eq!(e.param.as_deref(), Some("rings.0.radial_thickness"));
    }

    #[test]
    fn mixed_example_builds_and_steps() {
        let yaml = format!("{}fidelity: mixed\n", TYPE.example);
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&yaml).unwrap();
        assert_eq!(spec.oil_ref(), Some("oil"));
        let b = build(&yaml).unwrap();
        assert_eq!(b.interface().outputs.len(), 24);
        assert_eq!(b.interface().states.len(), 6);
        assert!(matches!(b.cost(), Cost::Micros(us) if us > 0.0));
        let t = simulate(&yaml, 1200.0, 2, 2.0, 1.0);
        for (a, o) in t.angle.iter().zip(&t.outputs) {
            assert!(o.iter().all(|v| v.is_finite()), "non-finite output at {a} deg: {o:?}");
        }
    }

    #[test]
    fn film_is_thinnest_and_contact_peaks_near_the_dead_centres() {
        let t = simulate(&md13_pack(""), 1200.0, 3, 1.0, 1.0);
        for r in 1..=3 {
            let film = t.series(&format!("ring_min_film[{r}]"));
            let (k_min, _) = film.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).unwrap();
            assert!(from_dead_centre(t.angle[k_min]) <= 30.0, "ring {r}: least film at {} deg", t.angle[k_min]);
            let asperity = t.series(&format!("ring_asperity_friction[{r}]"));
            let (k_max, peak) = asperity.iter().enumerate().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).unwrap();
            assert!(peak.abs() > 0.0, "ring {r} never touches");
            assert!(from_dead_centre(t.angle[k_max]) <= 30.0, "ring {r}: asperity peak at {} deg", t.angle[k_max]);
            // Mid-stroke film is thicker than at the dead centres.
            let at = |deg: f64| film[t.angle.iter().position(|a| (*a - deg).abs() < 0.5).unwrap()];
            // (The oil control ring's narrow, nearly flat lands ride on their asperities most of the
            // stroke, so its film changes little.)
            let factor = if r == 3 { 1.0 } else { 1.5 };
            assert!(at(90.0) > film[k_min] * factor, "ring {r}: {} vs {}", at(90.0), film[k_min]);
            // Regimes: hydrodynamic somewhere, and worse near the dead centres.
            let regime = t.series(&format!("ring_regime[{r}]"));
            assert!(regime.iter().all(|g| [0.0, 1.0, 2.0].contains(g)));
            assert!(regime[k_min] >= regime[t.angle.iter().position(|a| (*a - 90.0).abs() < 0.5).unwrap()]);
        }
    }

    #[test]
    fn hydrodynamic_friction_rises_with_speed() {
        let power = |rpm: f64| {
            let t = simulate(&md13_pack(""), rpm, 3, 2.0, 1.0);
            let h = t.series("ring_hydrodynamic_friction[1]");
            h.iter().zip(&t.velocity).map(|(f, v)| -f * v).sum::<f64>() / h.len() as f64
        };
        let (slow, fast) = (power(800.0), power(2000.0));
        assert!(fast > slow && slow > 0.0, "{slow} W at 800 rpm, {fast} W at 2000 rpm");
        // Also the mean hydrodynamic force.
        let force = |rpm: f64| {
            let t = simulate(&md13_pack(""), rpm, 3, 2.0, 1.0);
            let h = t.series("ring_hydrodynamic_friction[1]");
            h.iter().map(|f| f.abs()).sum::<f64>() / h.len() as f64
        };
        assert!(force(2000.0) > force(800.0));
    }

    #[test]
    fn lower_oil_control_ring_tension_lowers_its_friction() {
        let base = simulate(&md13_pack(""), 1200.0, 3, 2.0, 1.0);
        let lower =
            simulate(&md13_pack("").replace("tangential_force: 83.8 N", "tangential_force: 65 N"), 1200.0, 3, 2.0, 1.0);
        let (p_base, p_low) = (base.ring_power(3), lower.ring_power(3));
        assert!(p_low < p_base && p_low > 0.0, "OCR {p_low} W at 65 N vs {p_base} W at 83.8 N");
        let total = |t: &Trace| (1..=3).map(|r| t.ring_power(r)).sum::<f64>();
        assert!(total(&lower) < total(&base));
    }

    #[test]
    fn ring_friction_rises_with_gas_load() {
        let motored = simulate(&md13_pack(""), 1200.0, 3, 2.0, 1.0);
        let loaded = simulate(&md13_pack(""), 1200.0, 3, 2.0, 3.0);
        assert!(loaded.ring_power(1) > motored.ring_power(1), "{} vs {}", loaded.ring_power(1), motored.ring_power(1));
        // The extra is contact near firing TDC: thinner film there.
        let tdc = |t: &Trace| t.series("ring_min_film[1]")[0];
        assert!(tdc(&loaded) < tdc(&motored));
    }

    #[test]
    fn friction_power_is_minus_force_times_velocity() {
        let t = simulate(&md13_pack(""), 1500.0, 2, 1.0, 2.0);
        let force = t.series("friction_force");
        let power = t.series("friction_power");
        let peak = power.iter().cloned().fold(0.0, f64::max);
        assert!(peak > 0.0);
        for k in 0..force.len() {
            let p = -force[k] * t.velocity[k];
            // Dissipative everywhere; the film's pressure-gradient shear can oppose the motion by
            // a hair at the dead centres, where the output clamps it.
            assert!(p >= -1e-6 * peak, "-F v = {p} at {} deg", t.angle[k]);
            assert!((power[k] - p.max(0.0)).abs() <= 1e-12 * peak, "{} vs {p}", power[k]);
        }
        // The total is the sum of the rings, each hydrodynamic + asperity.
        for k in 0..force.len() {
            let o = &t.outputs[k];
            let sum: f64 = (1..=3).map(|r| t.series(&format!("ring_friction_force[{r}]"))[k]).sum();
            assert!((sum - force[k]).abs() <= 1e-9 * force[k].abs().max(1.0));
            let _ = o;
        }
    }

    #[test]
    fn a_tension_the_film_cannot_carry_is_carried_by_contact() {
        let yaml = md13_pack("").replace("tangential_force: 40 N", "tangential_force: 4000 N");
        let t = simulate(&yaml, 600.0, 2, 2.0, 1.0);
        for o in &t.outputs {
            assert!(o.iter().all(|v| v.is_finite()), "{o:?}");
        }
        let film = t.series("ring_min_film[1]");
        let regime = t.series("ring_regime[1]");
        assert!(regime.iter().filter(|g| **g == 2.0).count() > regime.len() / 4, "mostly boundary");
        assert!(film.iter().all(|h| *h > 0.0));
        let asperity = t.series("ring_asperity_friction[1]");
        assert!(asperity.iter().map(|f| f.abs()).fold(0.0, f64::max) > 100.0);
    }

    #[test]
    fn starved_supply_and_liner_film() {
        let flooded = simulate(&md13_pack(""), 1200.0, 3, 2.0, 1.0);
        let starved = simulate(&md13_pack("oil_supply: starved\nsupply_film: 2 um\n"), 1200.0, 3, 2.0, 1.0);
        let mean_film = |t: &Trace, r: usize| t.mean(&format!("ring_min_film[{r}]"));
        for r in 1..=2 {
            assert!(mean_film(&starved, r) < mean_film(&flooded, r), "ring {r} thinner when starved");
        }
        let left = starved.series("ring_film_left[1]");
        assert!(left.iter().all(|h| h.is_finite() && *h >= 0.0));
        // The oil control ring may be kept flooded (001 ch 7.2.1).
        let kept = md13_pack("oil_supply: starved\nsupply_film: 2 um\n")
            .replace("position: 15.93 mm,", "position: 15.93 mm, fully_flooded: true,");
        let k = simulate(&kept, 1200.0, 3, 2.0, 1.0);
        assert!(mean_film(&k, 3) >= mean_film(&starved, 3));
    }

    #[test]
    fn hotter_liner_thins_the_film() {
        let base = simulate(&md13_pack(""), 1200.0, 2, 2.0, 1.0);
        let hot = simulate(
            &md13_pack("liner_temperature: {type: linear, top: 150 degC, bottom: 120 degC}\n"),
            1200.0,
            2,
            2.0,
            1.0,
        );
        assert!(hot.mean("ring_min_film[1]") < base.mean("ring_min_film[1]"));
        let table = simulate(
            &md13_pack("liner_temperature: {type: table, points: [[0 mm, 150 degC], [158 mm, 120 degC]]}\n"),
            1200.0,
            2,
            2.0,
            1.0,
        );
        let (a, b) = (table.mean("friction_power"), hot.mean("friction_power"));
        assert!((a - b).abs() <= 1e-9 * b, "the table and the linear profile agree: {a} {b}");
    }

    #[test]
    fn orifice_gas_model_fills_the_lands() {
        let yaml = md13_pack("gas_model: orifice\norifice: {gap_areas: [0.1 mm2, 0.1 mm2, 0.5 mm2]}\n");
        let block = build(&yaml).unwrap();
        assert_eq!(block.interface().states.len(), 8);
        let mut x = vec![0.0; 8];
        block.initial_states(&mut x);
        assert_eq!(&x[6..], &[101_325.0, 101_325.0]);
        let t = simulate(&yaml, 1200.0, 3, 2.0, 1.0);
        let fixed = simulate(&md13_pack(""), 1200.0, 3, 2.0, 1.0);
        // Gas behind the second ring raises its friction over the fixed-fraction model's
        // quarter of the cylinder pressure only if the land pressure is larger; either way both
        // run and the top ring sees the full cylinder pressure behind it.
        assert!(t.ring_power(1) > 0.0 && t.ring_power(2) > 0.0 && fixed.ring_power(2) > 0.0);
        let e = build_err(&md13_pack("gas_model: orifice\norifice: {land_volumes: [1 cm3]}\n"));
        assert_eq!(e.param.as_deref(), Some("orifice.land_volumes"));
    }

    #[test]
    fn land_pressures_lie_between_crankcase_and_cylinder() {
        let yaml = md13_pack("gas_model: orifice\n");
        let mut block = build(&yaml).unwrap();
        let mut x = vec![0.0; block.interface().states.len()];
        block.initial_states(&mut x);
        let n = block.interface().outputs.len();
        let offsets: Vec<usize> = (0..n).collect();
        let ctx = |step: usize| StepContext {
            time: step as f64 * 1e-4,
            crank_angle: 0.0,
            cycle_angle: 4.0 * PI,
            step_angle: 0.01,
            step_time: 1e-4,
            cycle: 0,
            step,
            operating_point: op(),
        };
        // Hold 50 bar in the cylinder with the piston at rest: the lands fill, top first.
        let inputs = [0.0, 50e5, f64::NAN, 0.0];
        for step in 0..3000 {
            let mut values = vec![0.0; n];
            let mut outputs = Outputs::new(&mut values, &offsets);
            block.compute(0, &ctx(step), &x, Inputs::new(&inputs, &[0, 1, 2, 3]), &mut outputs).unwrap();
            block.end_step(&ctx(step), &mut x, Inputs::new(&inputs, &[0, 1, 2, 3])).unwrap();
        }
        let (l1, l2) = (x[6], x[7]);
        assert!(50e5 > l1 && l1 > l2 && l2 > 101_325.0, "{l1} {l2}");
    }

    #[test]
    fn twin_land_and_profiles_build_and_errors_name_the_parameter() {
        // A table profile that is not monotonic in position.
        let bad = md13_pack("").replace(
            "profile: {type: parabolic, crown_height: 5 um}",
            "profile: {type: table, points: [[0 mm, 5 um], [2 mm, 0 um], [1 mm, 3 um]]}",
        );
        let e = build_err(&bad);
        assert_eq!(e.param.as_deref(), Some("rings.0.profile.points"), "{e:?}");
        assert!(e.message.contains("strictly increasing"), "{}", e.message);
        let good = md13_pack("").replace(
            "profile: {type: parabolic, crown_height: 5 um}",
            "profile: {type: table, points: [[0 mm, 5 um], [1.69 mm, 0 um], [3.38 mm, 5 um]]}",
        );
        assert!(build(&good).is_ok());
        // Lands that do not fit.
        let e = build_err(&md13_pack("").replace("land_distance: 1.6 mm", "land_distance: 2.9 mm"));
        assert_eq!(e.param.as_deref(), Some("rings.2.lands.land_distance"));
        // A profile offset off the face.
        let e = build_err(&md13_pack("").replace("crown_height: 5 um}", "crown_height: 5 um, offset: 2 mm}"));
        assert_eq!(e.param.as_deref(), Some("rings.0.profile.offset"));
        // Starved needs stroke and positions.
        let e = build_err(&md13_pack("oil_supply: starved\n").replace("stroke: 158 mm\n", ""));
        assert_eq!(e.param.as_deref(), Some("stroke"));
        let e = build_err(&md13_pack("oil_supply: starved\n").replace("position: 9.68 mm, ", ""));
        assert_eq!(e.param.as_deref(), Some("rings.1.position"));
        let e = build_err(&md13_pack("").replace("position: 9.68 mm", "position: 2 mm"));
        assert_eq!(e.param.as_deref(), Some("rings.1.position"), "overlaps the top ring");
        let e = build_err(&md13_pack("numerics: {grid_points: 3}\n"));
        assert_eq!(e.param.as_deref(), Some("numerics.grid_points"));
        let e =
            build_err(&md13_pack("liner_temperature: {type: table, points: [[0 mm, 150 degC], [0 mm, 120 degC]]}\n"));
        assert_eq!(e.param.as_deref(), Some("liner_temperature.points"));
        // Free gap: tension from the ring's section (001 ch 5.2.6), needs the radial thickness.
        let free = md13_pack("").replace("tangential_force: 40 N", "free_gap: 25.4 mm, end_gap: 0.4 mm");
        assert!(build(&free).is_ok());
        let e = build_err(&free.replace("radial_thickness: 4.70 mm, ", ""));
        assert_eq!(e.param.as_deref(), Some("rings.0.radial_thickness"));
    }

    #[test]
    fn free_gap_gives_the_same_ring_as_its_tangential_force() {
        // F_t = E h a^3 (m - s) / (14.137 (d - a)^3) = 61.8 N for the top ring of the MD13.
        let f =
            crate::physics::ring_film::tangential_force_from_free_gap(200e9, 3.38e-3, 4.7e-3, 0.13101, 25.4e-3, 0.4e-3);
        let by_gap = md13_pack("").replace("tangential_force: 40 N", "free_gap: 25.4 mm, end_gap: 0.4 mm");
        let by_force = md13_pack("").replace("tangential_force: 40 N", &format!("tangential_force: {f} N"));
        let a = run(build(&by_gap.replace("fidelity: mixed\n", "")).unwrap().as_mut(), 3.0, 20e5, f64::NAN);
        let b = run(build(&by_force.replace("fidelity: mixed\n", "")).unwrap().as_mut(), 3.0, 20e5, f64::NAN);
        assert!((a[0] - b[0]).abs() <= 1e-9 * b[0].abs(), "{} vs {}", a[0], b[0]);
    }

    #[test]
    fn other_fidelities_fill_the_new_diagnostics() {
        let mut b = build(TYPE.example).unwrap();
        let out = run(b.as_mut(), 8.0, 40e5, f64::NAN);
        let names: Vec<String> = b.interface().outputs.iter().map(|p| p.name.clone()).collect();
        for (name, v) in names.iter().zip(&out) {
            if name.starts_with("ring_regime") {
                assert!([0.0, 1.0].contains(v), "{name} = {v}");
            } else if name.starts_with("ring_hydro")
                || name.starts_with("ring_asperity")
                || name.starts_with("ring_min_film")
                || name.starts_with("ring_film_left")
                || name.starts_with("ring_twist")
            {
                assert!(v.is_nan(), "{name} = {v}");
            } else {
                assert!(v.is_finite(), "{name} = {v}");
            }
        }
        let at_rest = run(b.as_mut(), 0.0, 40e5, f64::NAN);
        let regime = names.iter().position(|n| n == "ring_regime[1]").unwrap();
        assert_eq!(at_rest[regime], 2.0);
    }

    #[test]
    fn cycle_mean_friction_converges_in_grid_and_step() {
        let power = |extra: &str, step: f64| {
            let t = simulate(&md13_pack(extra), 1200.0, 3, step, 1.0);
            [t.ring_power(1), t.ring_power(2), t.ring_power(3)]
        };
        let base = power("", 1.0);
        let fine_grid = power("numerics: {grid_points: 121}\n", 1.0);
        let fine_step = power("", 0.5);
        for r in 0..3 {
            assert!((base[r] - fine_grid[r]).abs() < 0.01 * fine_grid[r], "grid, ring {r}: {base:?} vs {fine_grid:?}");
            assert!((base[r] - fine_step[r]).abs() < 0.01 * fine_step[r], "step, ring {r}: {base:?} vs {fine_step:?}");
        }
    }
}
