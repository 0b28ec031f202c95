//! The YAML side of the ring pack: the spec types (serde + schemars; their names and serde
//! attributes make the JSON schema and must not change), their defaults and the defaults'
//! sources. Validation is in `super::build` and the fidelities' builders.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::blocks::common::{default_liner_surface, default_oil, ProfileSpec, SurfaceSpec};
use crate::physics::piston_friction::DutyParameterCurve;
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
