//! The YAML side of the piston skirt: the spec type (serde + schemars; its name and serde
//! attributes make the JSON schema and must not change) and its defaults. Validation is in
//! `super::build` and the fidelities' builders.

use std::f64::consts::PI;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::blocks::common::{default_oil, ProfileSpec, SurfaceSpec};
use crate::units::{Angle, Length, Mass, MomentOfInertia, Ratio, Velocity};

/// How the skirt is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// Always-hydrodynamic duty-parameter skirt (004 eqs 5-6) with a Petroff floor.
    #[default]
    DutyParameter,
    /// 2D average Reynolds on both pads, Greenwood-Tripp contact and piston secondary motion
    /// (001 ch 5.3, 002 ch 3.3).
    Mixed,
}

fn default_skirt_arc() -> Angle {
    Angle(PI / 2.0)
}
fn default_skirt_coefficient() -> Ratio {
    Ratio(5.0)
}
fn default_skirt_exponent() -> Ratio {
    Ratio(0.5)
}

/// 002 table 3, piston skirt row.
pub const SKIRT_SURFACE_002: SurfaceSpec = SurfaceSpec {
    sigma_beta_eta: Ratio(0.059),
    sigma_over_beta: Ratio(0.0028),
    asperity_density: 1.04e9,
    youngs_modulus: crate::units::Pressure(200e9),
    poisson_ratio: Ratio(0.285),
};

/// A piston skirt.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PistonSkirtSpec {
    /// Model fidelity: `duty_parameter` (default, 004 eqs 5-6) or `mixed` (001 ch 5.3).
    #[serde(default)]
    pub fidelity: Fidelity,
    /// Cylinder bore.
    pub bore: Length,
    /// Axial length of the skirt L_s (004 eqs 5-6).
    pub skirt_length: Length,
    /// Circumferential arc of each of the two skirt sides (thrust and anti-thrust), in (0, 180]
    /// deg. Default 90 deg (the pad angles of the MD13 piston, 001 app. A). With `mixed`, the
    /// thrust (+x) pad's arc; see `anti_thrust_arc`.
    #[serde(default = "default_skirt_arc")]
    pub skirt_arc: Angle,
    /// Nominal radial clearance between skirt and liner (sets the Petroff floor; with `mixed`
    /// the clearance at the thrust axis where the barrel profile is lowest).
    pub clearance: Length,
    /// C of the skirt friction, f_s = C (eta |V| L_s / F_N)^m (004 eq 5). Default 5.
    #[serde(default = "default_skirt_coefficient")]
    pub skirt_coefficient: Ratio,
    /// m of the skirt friction (004 eq 5). Default 0.5.
    #[serde(default = "default_skirt_exponent")]
    pub skirt_exponent: Ratio,
    /// Name of the `oil` block.
    #[serde(default = "default_oil")]
    pub oil: String,
    /// `mixed`: distance of the piston-pin axis below the top edge of the skirt (001 app. A
    /// "position of top of skirt" 21 mm for the MD13). Required with `mixed`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skirt_top_above_pin: Option<Length>,
    /// `mixed`: lateral offset of the pin axis from the piston axis towards +x (the thrust side);
    /// the same as the con-rod's `pin_offset`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pin_offset: Option<Length>,
    /// `mixed`: arc of the anti-thrust (-x) pad. Default: `skirt_arc`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anti_thrust_arc: Option<Angle>,
    /// `mixed`: axial profile of the skirt (barrel), heights above its lowest point over
    /// `[0, skirt_length]` from the top edge. Default flat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSpec>,
    /// `mixed`: diametral ovality, the skirt's diameter across the thrust axis minus the one
    /// across the pin axis (001 fig 8.11). Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ovality: Option<Length>,
    /// `mixed`: radial clearance of the piston's top land to the liner; the skirt clearance must
    /// be smaller (the skirt guides the piston). Default: not checked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub land_clearance: Option<Length>,
    /// `mixed`: piston mass without the pin, for the axial inertia's moment about an offset pin
    /// and the lateral inertia. Default 0 (001 ch 5.3.1's quasi-static balance).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub piston_mass: Option<Mass>,
    /// `mixed`: piston-pin mass (lateral inertia at the pin). Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pin_mass: Option<Mass>,
    /// `mixed`: moment of inertia of the piston about its centre of gravity and the pin's
    /// direction. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub piston_inertia: Option<MomentOfInertia>,
    /// `mixed`: height of the piston's centre of gravity above the pin axis. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cg_above_pin: Option<Length>,
    /// `mixed`: skirt surface for Greenwood-Tripp. Default: the piston skirt row of 002 table 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skirt_surface: Option<SurfaceSpec>,
    /// `mixed`: liner surface. Default: the cylinder row of 002 table 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liner_surface: Option<SurfaceSpec>,
    /// `mixed`: boundary friction coefficient C_f of the asperity contact (002 eq 5). Default
    /// 0.215 (002 §3.2, as the ring pack).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary_friction_coefficient: Option<Ratio>,
    /// `mixed`: velocity scale of the regularised sign of the asperity friction at the dead
    /// centres (numerical). Default 0.01 m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regularisation_velocity: Option<Velocity>,
    /// `mixed`: grid intervals along the skirt, per pad. Default 16.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_intervals: Option<usize>,
    /// `mixed`: grid intervals across half a pad (the pads are symmetric). Default 6.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circumferential_intervals: Option<usize>,
}
