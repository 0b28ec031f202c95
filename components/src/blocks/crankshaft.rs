//! Crankshaft block (`type: crankshaft`): crank angle and speed, the throw angle of every
//! cylinder, the statically determinate main-bearing loads and the torque balance.
//!
//! Speed is prescribed (the operating point's `speed`, a dynamometer holding it): the
//! kinematics come from the step's crank angle. Later fidelities (single inertia, torsional
//! lumped masses: DESIGN physics map, 004 "transient crank dynamics") replace the internal
//! `SpeedSource` without changing the ports.
//!
//! Geometry and conventions (the shared contract):
//! - the cycle angle `theta` is 0 at firing TDC of the first cylinder in the firing order;
//!   cylinder `k` fires at its offset `phi_k` and its throw angle is `th_k = (theta - phi_k) mod
//!   cycle`; even firing puts the cylinder at 0-based firing position `p` at `p cycle / n`;
//! - the crank turns counterclockwise seen from the front; cylinder `k`'s axis is tilted by its
//!   bank angle `alpha_k` from vertical (inline: 0; V: bank 1 at `-bank_angle/2`, bank 2 at
//!   `+bank_angle/2`), and a vector in its frame is rotated by `alpha_k` into the engine frame;
//! - the crank pin of cylinder `k` is at `r (-sin th_k, cos th_k)` in its frame, i.e. at angle
//!   `psi_k = th_k + alpha_k` from vertical in the engine frame. Cylinders sharing a throw must
//!   agree on `psi` (checked at build);
//! - each throw's force (the rod forces of its cylinders in the engine frame plus the
//!   centrifugal force `U omega^2` of its unbalance and counterweights) is split between the two
//!   main bearings around it by the lever rule (the shaft cut at every main: statically
//!   determinate, the two-bearing model of 004 "the load may be calculated as the contribution
//!   of only the two cylinders between which the bearing is situated"); a throw outside the
//!   mains goes to the nearest main. `main_load[j]` is the force the journal exerts on shell `j`,
//!   so the main loads add up to the throw forces.
//! - `mechanism_torque` = sum of `(r_pin x F)_z` of the throw forces (counterclockwise positive,
//!   driving); with the speed held, `drive_torque = drag_torque - mechanism_torque` is what the
//!   dynamometer applies.

use std::f64::consts::PI;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_positive, Block, BlockError, BlockSpec, BuildContext, BuildError, FrictionGroup, Inputs, Interface,
    OutputPhase, Outputs, Quantity, StepContext,
};
use crate::physics::beam::lever_split;
use crate::units::{Angle, Length, MassRadius};

/// Cylinder arrangement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Layout {
    /// All cylinders vertical, one bank.
    #[default]
    Inline,
    /// Two banks at `bank_angle` to each other, symmetric about vertical.
    V,
}

fn default_counterweight_angle() -> Angle {
    Angle(PI)
}

/// A counterweight on a throw.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Counterweight {
    /// Throw number (1-based) it sits on; its force is split between the mains like the throw's.
    pub throw: u32,
    /// Unbalance (mass times radius of its centre of mass), >= 0.
    pub unbalance: MassRadius,
    /// Angle of the counterweight from its crank pin, in the direction of rotation. Default 180 deg.
    #[serde(default = "default_counterweight_angle")]
    pub angle_from_pin: Angle,
}

/// A crankshaft with prescribed speed.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CrankshaftSpec {
    /// `inline` (default) or `v`.
    #[serde(default)]
    pub layout: Layout,
    /// Number of cylinders.
    pub cylinders: u32,
    /// Firing order as cylinder numbers, a permutation of 1..cylinders (`[1, 5, 3, 6, 2, 4]`).
    pub firing_order: Vec<u32>,
    /// Crank radius r (half the stroke): the crank pin's distance from the axis.
    pub crank_radius: Length,
    /// Firing offset of every cylinder in cylinder order: the cycle angle of its firing TDC, in
    /// [0, cycle), 0 for the first in the firing order and increasing along it. Default: even
    /// firing, `p * cycle / n` for the cylinder at 0-based firing position p.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub firing_offsets: Option<Vec<Angle>>,
    /// Angle between the two banks (`v` only), in (0, 180] deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bank_angle: Option<Angle>,
    /// Bank (1 or 2) of every cylinder in cylinder order (`v` only). Bank 1 is at -bank_angle/2
    /// from vertical, bank 2 at +bank_angle/2. Default: odd cylinders bank 1, even bank 2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cylinder_bank: Option<Vec<u32>>,
    /// Throw (crank pin) number of every cylinder in cylinder order. Default: inline, cylinder k
    /// on throw k; v, cylinders 2t-1 and 2t share throw t.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cylinder_throw: Option<Vec<u32>>,
    /// Number of main bearings. Default: throws + 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub main_bearings: Option<u32>,
    /// Axial position of every main bearing, strictly increasing. Default: 0, 1, .., m-1 (only
    /// ratios matter, so pitch units are fine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub main_positions: Option<Vec<Length>>,
    /// Axial position of every throw. Default: throw t midway between mains t and t+1 (needs
    /// main_bearings = throws + 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub throw_positions: Option<Vec<Length>>,
    /// Net rotating unbalance of every throw (pin and webs), acting at the pin angle, >= 0.
    /// Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub throw_unbalance: Option<Vec<MassRadius>>,
    /// Counterweights. Default none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub counterweights: Vec<Counterweight>,
}

crate::ports! {
    inputs {
        throw_force: optional(Quantity::ForceVector, 0.0, "force the rod (or bobweight) of cylinder k exerts on its crank pin, in cylinder k's frame; open: \
             nothing on the pin (a bare crankshaft)").array(),
        drag_torque: summing(Quantity::Torque, "friction torques referred to the crank (summed)"),
    }
    outputs {
        angle: output(Quantity::Angle, "cycle crank angle, 0 at firing TDC of the first cylinder in the firing order"),
        speed: output(Quantity::AngularVelocity, "crankshaft angular velocity"),
        throw_angle: output(Quantity::Angle, "crank angle of cylinder k from its own firing TDC, in [0, cycle)").array(),
        main_load: output(Quantity::ForceVector, "force the journal exerts on main bearing shell j, engine frame").array(),
        mechanism_torque: output(Quantity::Torque, "torque of the throw forces about the crank axis, counterclockwise (driving) positive"),
        drive_torque: output(Quantity::Torque, "torque the dynamometer applies to hold the speed: drag_torque - mechanism_torque"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "crankshaft",
    summary: "Crankshaft with prescribed speed: throw angles, main-bearing loads (lever rule), drive torque",
    sources: "statically determinate main loads (004, two mains per throw); slider-crank conventions (001)",
    fidelities: &[],
    default_group: None,
    ports: PORTS,
    example: "type: crankshaft\ncylinders: 4\nfiring_order: [1, 3, 4, 2]\ncrank_radius: 45 mm\n",
    schema,
    roles: crate::block::Roles {
        dynamometer_torque: Some(OUT.drive_torque),
        teardown: crate::block::Teardown::Crankshaft {
            throw_force: IN.throw_force,
            throw_angle: OUT.throw_angle,
            speed: OUT.speed,
        },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <CrankshaftSpec as JsonSchema>::json_schema(g)
}

/// `x` wrapped into (-pi, pi].
fn wrap_pi(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y == -PI {
        PI
    } else {
        y
    }
}

/// Most cylinders a crankshaft has (the engine's limit, 256): its port arrays, throws and
/// mains are sized by them; and so at most 257 main bearings.
const MAX_CYLINDERS: u32 = 256;

/// Check that `order` is a permutation of 1..=n; the message says what is wrong.
fn check_permutation(order: &[u32], n: usize) -> Result<(), String> {
    if order.len() != n {
        return Err(format!("lists {} cylinders but the engine has {n}", order.len()));
    }
    let mut seen = vec![false; n];
    for &c in order {
        if c == 0 || c as usize > n {
            return Err(format!("cylinder {c} does not exist (cylinders are numbered 1..{n})"));
        }
        if seen[c as usize - 1] {
            return Err(format!("cylinder {c} appears more than once"));
        }
        seen[c as usize - 1] = true;
    }
    Ok(())
}

/// Even firing offsets (rad) in cylinder order: the cylinder at 0-based position p of
/// `firing_order` fires at `p * cycle / n`.
pub fn even_firing_offsets(firing_order: &[u32], cycle: f64) -> Vec<f64> {
    let n = firing_order.len();
    let mut offsets = vec![0.0; n];
    for (p, &c) in firing_order.iter().enumerate() {
        offsets[c as usize - 1] = p as f64 * cycle / n as f64;
    }
    offsets
}

/// Rotate `v` counterclockwise by `(cos a, sin a)`.
#[inline]
fn rotate(v: [f64; 2], (c, s): (f64, f64)) -> [f64; 2] {
    [v[0] * c - v[1] * s, v[0] * s + v[1] * c]
}

/// Torque about the crank axis (counterclockwise positive) of `force` applied at the pin of a
/// throw at angle `throw_angle` and radius `r`, both in the cylinder frame:
/// pin `p = r(-sin th, cos th)`, `T = p_x F_y - p_y F_x`.
pub fn pin_torque(crank_radius: f64, throw_angle: f64, force: [f64; 2]) -> f64 {
    let (s, c) = throw_angle.sin_cos();
    crank_radius * (-s * force[1] - c * force[0])
}

/// Where the crankshaft's angle and speed come from. Later: single inertia, torsional masses.
#[derive(Clone, Copy, Debug)]
enum SpeedSource {
    /// Held by the dynamometer at the operating point's speed; the angle is the step's.
    Prescribed,
}

impl SpeedSource {
    fn angle(self, ctx: &StepContext) -> f64 {
        match self {
            SpeedSource::Prescribed => ctx.crank_angle,
        }
    }
    fn speed(self, ctx: &StepContext) -> f64 {
        match self {
            SpeedSource::Prescribed => ctx.operating_point.speed,
        }
    }
}

/// A rotating unbalance on a throw: magnitude (kg.m) and angle from the pin (rad).
#[derive(Clone, Copy, Debug)]
struct Unbalance {
    mass_radius: f64,
    angle_from_pin: f64,
}

/// One throw at runtime.
#[derive(Clone, Debug)]
struct Throw {
    /// Cylinder indices (0-based) on this throw.
    cylinders: Vec<usize>,
    /// Unbalances rotating with it.
    unbalances: Vec<Unbalance>,
    /// Lever-rule split onto the mains.
    split: [(usize, f64); 2],
}

/// The built crankshaft.
struct Crankshaft {
    interface: Interface,
    speed_source: SpeedSource,
    crank_radius: f64,
    /// Firing offsets (rad) per cylinder.
    offsets: Vec<f64>,
    /// Axis angle (rad) and its (cos, sin) per cylinder.
    axis_angle: Vec<f64>,
    axis_rotation: Vec<(f64, f64)>,
    throws: Vec<Throw>,
    in_throw_force: Vec<usize>,
    in_drag_torque: usize,
    out_angle: usize,
    out_speed: usize,
    out_throw_angle: Vec<usize>,
    out_main_load: Vec<usize>,
    out_mechanism_torque: usize,
    out_drive_torque: usize,
    main_scratch: Vec<[f64; 2]>,
}

#[typetag::serde(name = "crankshaft")]
impl BlockSpec for CrankshaftSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        if self.cylinders == 0 || self.cylinders > MAX_CYLINDERS {
            let why = match self.cylinders {
                0 => "must be at least 1".to_string(),
                n => format!("{n} cylinders, more than {MAX_CYLINDERS}"),
            };
            return Err(BuildError::param("cylinders", why)
                .valid(format!("a whole number from 1 to {MAX_CYLINDERS}")));
        }
        let n = self.cylinders as usize;
        let crank_radius = require_positive("crank_radius", self.crank_radius.si())?;
        check_permutation(&self.firing_order, n).map_err(|why| {
            BuildError::param(
                "firing_order",
                format!("{:?} is not a permutation of the cylinders: it {why}", self.firing_order),
            )
            .valid(format!("every cylinder number 1..{n} exactly once, e.g. {:?}", (1..=n).collect::<Vec<_>>()))
        })?;
        if ctx.strokes == 0 {
            return Err(BuildError::block("the engine has 0 strokes per cycle"));
        }
        let cycle = ctx.strokes as f64 * PI;
        let offsets = self.firing_offsets(n, cycle)?;
        let axis_angle = self.axis_angles(n)?;
        let cylinder_throw = self.cylinder_throws(n)?;
        let throw_count = cylinder_throw.iter().copied().max().unwrap_or(0) + 1;
        self.check_shared_pins(&cylinder_throw, &offsets, &axis_angle)?;

        // Mains and throw positions.
        let mains = match self.main_bearings {
            Some(m) if m == 0 || m > MAX_CYLINDERS + 1 => {
                return Err(BuildError::param("main_bearings", format!("{m} main bearings"))
                    .valid(format!("a whole number from 1 to {}", MAX_CYLINDERS + 1)));
            }
            Some(m) => m as usize,
            None => throw_count + 1,
        };
        let main_positions: Vec<f64> = match &self.main_positions {
            Some(p) => {
                if p.len() != mains {
                    return Err(BuildError::param(
                        "main_positions",
                        format!("lists {} positions for {mains} main bearings", p.len()),
                    )
                    .valid(format!("{mains} axial positions, strictly increasing")));
                }
                let z: Vec<f64> = p.iter().map(|l| l.si()).collect();
                if let Some(j) = z.windows(2).position(|w| w[1] <= w[0]) {
                    return Err(BuildError::param(
                        "main_positions",
                        format!("main {} at {} m is not beyond main {} at {} m", j + 2, z[j + 1], j + 1, z[j]),
                    )
                    .valid("strictly increasing axial positions"));
                }
                z
            }
            None => (0..mains).map(|j| j as f64).collect(),
        };
        let throw_positions: Vec<f64> = match &self.throw_positions {
            Some(p) => {
                if p.len() != throw_count {
                    return Err(BuildError::param(
                        "throw_positions",
                        format!("lists {} positions for {throw_count} throws", p.len()),
                    )
                    .valid(format!("{throw_count} axial positions, one per throw")));
                }
                p.iter().map(|l| l.si()).collect()
            }
            None if mains == throw_count + 1 => {
                (0..throw_count).map(|t| 0.5 * (main_positions[t] + main_positions[t + 1])).collect()
            }
            None => {
                return Err(BuildError::param(
                    "throw_positions",
                    format!(
                        "{throw_count} throws on {mains} main bearings: the default (each throw between two consecutive mains) needs {} mains",
                        throw_count + 1
                    ),
                )
                .valid(format!("{throw_count} axial positions on the scale of main_positions")));
            }
        };

        // Unbalances.
        let mut unbalances: Vec<Vec<Unbalance>> = vec![Vec::new(); throw_count];
        if let Some(u) = &self.throw_unbalance {
            if u.len() != throw_count {
                return Err(BuildError::param(
                    "throw_unbalance",
                    format!("lists {} values for {throw_count} throws", u.len()),
                )
                .valid(format!("{throw_count} unbalances (kg.m), one per throw")));
            }
            for (t, v) in u.iter().enumerate() {
                let mass_radius = v.si();
                if !(mass_radius >= 0.0 && mass_radius.is_finite()) {
                    return Err(BuildError::param(
                        "throw_unbalance",
                        format!("throw {} has unbalance {mass_radius} kg.m", t + 1),
                    )
                    .valid("a magnitude >= 0 (it acts at the pin angle)"));
                }
                if mass_radius > 0.0 {
                    unbalances[t].push(Unbalance { mass_radius, angle_from_pin: 0.0 });
                }
            }
        }
        for (i, cw) in self.counterweights.iter().enumerate() {
            if cw.throw == 0 || cw.throw as usize > throw_count {
                return Err(BuildError::param(
                    "counterweights",
                    format!("counterweight {} is on throw {}, which does not exist", i + 1, cw.throw),
                )
                .valid(format!("a throw number 1..{throw_count}")));
            }
            let mass_radius = cw.unbalance.si();
            if !(mass_radius >= 0.0 && mass_radius.is_finite()) {
                return Err(BuildError::param(
                    "counterweights",
                    format!("counterweight {} has unbalance {mass_radius} kg.m", i + 1),
                )
                .valid("a magnitude >= 0 (its direction is angle_from_pin)"));
            }
            unbalances[cw.throw as usize - 1].push(Unbalance { mass_radius, angle_from_pin: cw.angle_from_pin.si() });
        }

        let throws: Vec<Throw> = (0..throw_count)
            .map(|t| Throw {
                cylinders: (0..n).filter(|&k| cylinder_throw[k] == t).collect(),
                unbalances: std::mem::take(&mut unbalances[t]),
                split: lever_split(&main_positions, throw_positions[t]),
            })
            .collect();

        let interface = Interface::with_arrays(
            &PORTS,
            &[(IN.throw_force.into(), n), (OUT.throw_angle.into(), n), (OUT.main_load.into(), mains)],
        )
        .section("kinematics", &[OUT.angle, OUT.speed, OUT.throw_angle], &[])
        .section("loads", &[OUT.main_load, OUT.mechanism_torque], &[IN.throw_force])
        .section("torque", &[OUT.drive_torque], &[IN.throw_force, IN.drag_torque]);
        let block = Crankshaft {
            speed_source: SpeedSource::Prescribed,
            crank_radius,
            axis_rotation: axis_angle.iter().map(|a| (a.cos(), a.sin())).collect(),
            axis_angle,
            offsets,
            throws,
            in_throw_force: interface.input_members(IN.throw_force).collect(),
            in_drag_torque: interface.input(IN.drag_torque),
            out_angle: interface.output(OUT.angle),
            out_speed: interface.output(OUT.speed),
            out_throw_angle: interface.output_members(OUT.throw_angle).collect(),
            out_main_load: interface.output_members(OUT.main_load).collect(),
            out_mechanism_torque: interface.output(OUT.mechanism_torque),
            out_drive_torque: interface.output(OUT.drive_torque),
            main_scratch: vec![[0.0; 2]; mains],
            interface,
        };
        Ok(Box::new(block))
    }
}

impl CrankshaftSpec {
    /// Firing offsets (rad) per cylinder, explicit or even.
    fn firing_offsets(&self, n: usize, cycle: f64) -> Result<Vec<f64>, BuildError> {
        let Some(given) = &self.firing_offsets else {
            return Ok(even_firing_offsets(&self.firing_order, cycle));
        };
        let cycle_deg = cycle.to_degrees();
        if given.len() != n {
            return Err(BuildError::param(
                "firing_offsets",
                format!("lists {} offsets for {n} cylinders", given.len()),
            )
            .valid(format!("{n} angles in cylinder order, each in [0, {cycle_deg} deg)")));
        }
        let offsets: Vec<f64> = given.iter().map(|a| a.si()).collect();
        for (k, &phi) in offsets.iter().enumerate() {
            if !(0.0..cycle).contains(&phi) {
                return Err(BuildError::param(
                    "firing_offsets",
                    format!("cylinder {} fires at {} deg, outside the cycle", k + 1, phi.to_degrees()),
                )
                .valid(format!("angles in [0, {cycle_deg} deg)")));
            }
        }
        let first = self.firing_order[0] as usize - 1;
        if offsets[first] != 0.0 {
            return Err(BuildError::param(
                "firing_offsets",
                format!(
                    "cylinder {} fires first in the firing order but has offset {} deg",
                    first + 1,
                    offsets[first].to_degrees()
                ),
            )
            .valid("offset 0 for the first cylinder of the firing order (the cycle angle starts at its firing TDC)"));
        }
        for w in self.firing_order.windows(2) {
            let (a, b) = (w[0] as usize - 1, w[1] as usize - 1);
            if offsets[b] <= offsets[a] {
                return Err(BuildError::param(
                    "firing_offsets",
                    format!(
                        "cylinder {} follows cylinder {} in the firing order but fires at {} deg, not after {} deg",
                        b + 1,
                        a + 1,
                        offsets[b].to_degrees(),
                        offsets[a].to_degrees()
                    ),
                )
                .valid("offsets increasing along the firing order"));
            }
        }
        Ok(offsets)
    }

    /// The default banks of a V: odd cylinders bank 1, even bank 2.
    fn default_banks(n: usize) -> Vec<u32> {
        (1..=n).map(|k| if k % 2 == 1 { 1 } else { 2 }).collect()
    }

    /// Axis angle (rad from vertical, counterclockwise) per cylinder.
    fn axis_angles(&self, n: usize) -> Result<Vec<f64>, BuildError> {
        match self.layout {
            Layout::Inline => {
                if self.bank_angle.is_some() {
                    return Err(BuildError::param("bank_angle", "is only for layout `v`; this crankshaft is inline")
                        .valid("remove bank_angle, or set layout: v"));
                }
                if self.cylinder_bank.is_some() {
                    return Err(BuildError::param(
                        "cylinder_bank",
                        "is only for layout `v`; this crankshaft is inline",
                    )
                    .valid("remove cylinder_bank, or set layout: v"));
                }
                Ok(vec![0.0; n])
            }
            Layout::V => {
                let Some(bank) = self.bank_angle else {
                    return Err(BuildError::param("bank_angle", "layout `v` needs the angle between the banks")
                        .valid("an angle in (0, 180] deg, e.g. 90 deg"));
                };
                let bank = bank.si();
                if !(bank > 0.0 && bank <= PI) {
                    return Err(BuildError::param("bank_angle", format!("{} deg is not a V", bank.to_degrees()))
                        .valid("an angle in (0, 180] deg"));
                }
                let banks = match &self.cylinder_bank {
                    Some(b) => {
                        if b.len() != n {
                            return Err(BuildError::param(
                                "cylinder_bank",
                                format!("lists {} banks for {n} cylinders", b.len()),
                            )
                            .valid(format!("{n} values, 1 or 2, in cylinder order")));
                        }
                        if let Some(k) = b.iter().position(|&x| x != 1 && x != 2) {
                            return Err(BuildError::param(
                                "cylinder_bank",
                                format!("cylinder {} is on bank {}", k + 1, b[k]),
                            )
                            .valid("1 (at -bank_angle/2) or 2 (at +bank_angle/2)"));
                        }
                        b.clone()
                    }
                    None => Self::default_banks(n),
                };
                Ok(banks.iter().map(|&b| if b == 1 { -bank / 2.0 } else { bank / 2.0 }).collect())
            }
        }
    }

    /// Throw index (0-based) per cylinder.
    fn cylinder_throws(&self, n: usize) -> Result<Vec<usize>, BuildError> {
        let throws: Vec<u32> = match &self.cylinder_throw {
            Some(t) => {
                if t.len() != n {
                    return Err(BuildError::param(
                        "cylinder_throw",
                        format!("lists {} throws for {n} cylinders", t.len()),
                    )
                    .valid(format!("{n} throw numbers (from 1) in cylinder order")));
                }
                t.clone()
            }
            None => match self.layout {
                Layout::Inline => (1..=n as u32).collect(),
                Layout::V => (1..=n as u32).map(|k| k.div_ceil(2)).collect(),
            },
        };
        if let Some(k) = throws.iter().position(|&t| t == 0) {
            return Err(BuildError::param("cylinder_throw", format!("cylinder {} is on throw 0", k + 1))
                .valid("throw numbers from 1"));
        }
        let count = *throws.iter().max().unwrap_or(&0) as usize;
        // `n` cylinders leave a throw of 1..=n+1 empty if any is: the search stops there (a
        // throw number of 4e9 would otherwise take as many searches).
        if let Some(t) = (1..=count.min(n + 1) as u32).find(|t| !throws.contains(t)) {
            return Err(BuildError::param(
                "cylinder_throw",
                format!("throw {t} carries no cylinder, but throws up to {count} do"),
            )
            .valid("throw numbers 1..T each used by at least one cylinder"));
        }
        Ok(throws.iter().map(|&t| t as usize - 1).collect())
    }

    /// Cylinders sharing a crank pin must put it at the same angle: `alpha - phi` equal modulo a
    /// revolution.
    fn check_shared_pins(&self, throws: &[usize], offsets: &[f64], axis: &[f64]) -> Result<(), BuildError> {
        const TOL: f64 = 1e-6;
        let n = throws.len();
        for j in 0..n {
            for k in j + 1..n {
                if throws[j] != throws[k] {
                    continue;
                }
                let mismatch = wrap_pi((axis[k] - offsets[k]) - (axis[j] - offsets[j]));
                if mismatch.abs() <= TOL {
                    continue;
                }
                let param = if self.firing_offsets.is_some() { "firing_offsets" } else { "firing_order" };
                let needed = (axis[k] - axis[j]).to_degrees().rem_euclid(360.0);
                let mut valid = format!(
                    "firing offsets where cylinder {} reaches its TDC {needed} deg (mod 360 deg) after cylinder {}, \
                     or cylinder_throw giving them separate throws (split pins)",
                    k + 1,
                    j + 1
                );
                let swapped = wrap_pi((-axis[k] - offsets[k]) - (-axis[j] - offsets[j]));
                if self.layout == Layout::V && swapped.abs() <= TOL {
                    let banks: Vec<u32> = match &self.cylinder_bank {
                        Some(b) => b.iter().map(|&x| 3 - x).collect(),
                        None => Self::default_banks(n).iter().map(|&x| 3 - x).collect(),
                    };
                    valid = format!("the banks swapped (cylinder_bank: {banks:?}) fit this firing order; or {valid}");
                }
                return Err(BuildError::param(
                    param,
                    format!(
                        "cylinders {} and {} share throw {} but their firing offsets ({} and {} deg) and axis angles \
                         ({} and {} deg) put that pin {} deg apart",
                        j + 1,
                        k + 1,
                        throws[j] + 1,
                        offsets[j].to_degrees(),
                        offsets[k].to_degrees(),
                        axis[j].to_degrees(),
                        axis[k].to_degrees(),
                        mismatch.to_degrees().abs()
                    ),
                )
                .valid(valid));
            }
        }
        Ok(())
    }
}

impl Crankshaft {
    /// Throw angle (rad, [0, cycle)) of cylinder `k` at cycle angle `theta`.
    #[inline]
    fn throw_angle(&self, k: usize, theta: f64, cycle: f64) -> f64 {
        (theta - self.offsets[k]).rem_euclid(cycle)
    }
}

impl Block for Crankshaft {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    /// The throw angles are one sawtooth delayed by each cylinder's firing offset; the
    /// prescribed speed is constant; the angle is the crank angle.
    fn output_phases(&self) -> Vec<OutputPhase> {
        let mut phases = vec![OutputPhase::Derived; self.interface.outputs.len()];
        phases[self.out_speed] = OutputPhase::Invariant;
        phases[self.out_angle] = OutputPhase::CrankAngle;
        for (k, &o) in self.out_throw_angle.iter().enumerate() {
            phases[o] = OutputPhase::Delayed { family: 0, delay: self.offsets[k] };
        }
        phases
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        None
    }

    fn compute(
        &mut self,
        section: usize,
        ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let theta = self.speed_source.angle(ctx);
        let omega = self.speed_source.speed(ctx);
        let cycle = ctx.cycle_angle;
        match section {
            0 => {
                outputs.set(self.out_angle, theta);
                outputs.set(self.out_speed, omega);
                for k in 0..self.offsets.len() {
                    outputs.set(self.out_throw_angle[k], self.throw_angle(k, theta, cycle));
                }
            }
            1 => {
                let mut mechanism_torque = 0.0;
                for main in self.main_scratch.iter_mut() {
                    *main = [0.0; 2];
                }
                for throw in &self.throws {
                    let mut force = [0.0; 2];
                    for &k in &throw.cylinders {
                        let f = inputs.vector(self.in_throw_force[k]);
                        mechanism_torque += pin_torque(self.crank_radius, self.throw_angle(k, theta, cycle), f);
                        let fe = rotate(f, self.axis_rotation[k]);
                        force[0] += fe[0];
                        force[1] += fe[1];
                    }
                    if !throw.unbalances.is_empty() {
                        // Pin angle in the engine frame, from the throw's first cylinder.
                        let k0 = throw.cylinders[0];
                        let pin = self.throw_angle(k0, theta, cycle) + self.axis_angle[k0];
                        for u in &throw.unbalances {
                            let (s, c) = (pin + u.angle_from_pin).sin_cos();
                            let magnitude = u.mass_radius * omega * omega;
                            force[0] -= magnitude * s;
                            force[1] += magnitude * c;
                        }
                    }
                    for &(j, w) in &throw.split {
                        self.main_scratch[j][0] += w * force[0];
                        self.main_scratch[j][1] += w * force[1];
                    }
                }
                for (j, load) in self.main_scratch.iter().enumerate() {
                    outputs.set_vector(self.out_main_load[j], *load);
                }
                outputs.set(self.out_mechanism_torque, mechanism_torque);
            }
            2 => {
                let mechanism_torque = outputs.get(self.out_mechanism_torque);
                outputs.set(self.out_drive_torque, inputs.get(self.in_drag_torque) - mechanism_torque);
            }
            _ => return Err(BlockError::new(format!("crankshaft has no section {section}"))),
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::test_support::TestBuild;

    const SPEED: f64 = 150.0;

    fn ctx_at(theta_deg: f64) -> StepContext {
        StepContext {
            time: 0.0,
            crank_angle: theta_deg.to_radians(),
            cycle_angle: 4.0 * PI,
            step_angle: 0.5f64.to_radians(),
            step_time: 0.5f64.to_radians() / SPEED,
            cycle: 0,
            step: 0,
            operating_point: OperatingPoint {
                speed: SPEED,
                oil_temperature: 363.15,
                mode: EngineMode::Motored,
                load: 1.0,
            },
        }
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        TestBuild::new(yaml).name("crank").operating_point(ctx_at(0.0).operating_point).try_build()
    }

    fn build_err(yaml: &str) -> BuildError {
        TestBuild::new(yaml).name("crank").operating_point(ctx_at(0.0).operating_point).error()
    }

    /// Run every section with the given throw forces (per cylinder) and drag torque; returns the
    /// outputs by name.
    fn run(block: &mut dyn Block, theta_deg: f64, forces: &[[f64; 2]], drag: f64) -> impl Fn(&str) -> Vec<f64> {
        let iface = block.interface().clone();
        let mut inputs = Vec::new();
        let mut in_offsets = Vec::new();
        for p in &iface.inputs {
            in_offsets.push(inputs.len());
            if let Some(k) = p.name.strip_prefix("throw_force[") {
                let k: usize = k.trim_end_matches(']').parse().unwrap();
                inputs.extend_from_slice(&forces[k - 1]);
            } else {
                inputs.push(drag);
            }
        }
        let mut out_offsets = Vec::new();
        let mut width = 0;
        for p in &iface.outputs {
            out_offsets.push(width);
            width += p.quantity.width();
        }
        let mut values = vec![f64::NAN; width];
        let ctx = ctx_at(theta_deg);
        for s in 0..iface.sections.len() {
            let mut outputs = Outputs::new(&mut values, &out_offsets);
            block.compute(s, &ctx, &[], Inputs::new(&inputs, &in_offsets), &mut outputs).unwrap();
        }
        move |name: &str| {
            let i = iface.outputs.iter().position(|p| p.name == name).unwrap_or_else(|| panic!("no output {name}"));
            values[out_offsets[i]..out_offsets[i] + iface.outputs[i].quantity.width()].to_vec()
        }
    }

    fn throw_angles_deg(block: &mut dyn Block, n: usize, theta_deg: f64) -> Vec<f64> {
        let out = run(block, theta_deg, &vec![[0.0; 2]; n], 0.0);
        (1..=n).map(|k| out(&format!("throw_angle[{k}]"))[0].to_degrees()).collect()
    }

    fn assert_close(a: &[f64], b: &[f64], tol: f64) {
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= tol, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn example_builds_with_sections_and_array_ports() {
        let b = build(TYPE.example).unwrap();
        let iface = b.interface();
        assert_eq!(iface.inputs.len(), 5);
        assert_eq!(iface.outputs.iter().filter(|p| p.name.starts_with("main_load[")).count(), 5);
        assert_eq!(iface.sections.len(), 3);
        assert!(iface.sections[0].reads.is_empty());
        assert_eq!(iface.sections[1].reads, vec![0, 1, 2, 3]);
        assert_eq!(iface.sections[2].reads, vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn inline_six_firing_offsets() {
        let mut b =
            build("type: crankshaft\ncylinders: 6\nfiring_order: [1, 5, 3, 6, 2, 4]\ncrank_radius: 79 mm\n").unwrap();
        // Offsets in cylinder order: 1:0, 2:480, 3:240, 4:600, 5:120, 6:360 deg, so at theta = 0
        // the throw angles are (-offset) mod 720.
        assert_close(&throw_angles_deg(b.as_mut(), 6, 0.0), &[0.0, 240.0, 480.0, 120.0, 600.0, 360.0], 1e-9);
        // At 130 deg: 1 at 130, 5 at 10 (fired at 120).
        assert_close(&throw_angles_deg(b.as_mut(), 6, 130.0), &[130.0, 370.0, 610.0, 250.0, 10.0, 490.0], 1e-9);
        let out = run(b.as_mut(), 130.0, &[[0.0; 2]; 6], 0.0);
        assert!((out("angle")[0] - 130f64.to_radians()).abs() < 1e-15);
        assert_eq!(out("speed")[0], SPEED);
    }

    #[test]
    fn explicit_offsets_are_used_and_checked() {
        let mut b = build(
            "type: crankshaft\ncylinders: 2\nfiring_order: [1, 2]\ncrank_radius: 40 mm\nfiring_offsets: [0 deg, 180 deg]\n",
        )
        .unwrap();
        assert_close(&throw_angles_deg(b.as_mut(), 2, 0.0), &[0.0, 540.0], 1e-9);
        let e = build_err(
            "type: crankshaft\ncylinders: 2\nfiring_order: [2, 1]\ncrank_radius: 40 mm\nfiring_offsets: [0 deg, 180 deg]\n",
        );
        assert_eq!(e.param.as_deref(), Some("firing_offsets"));
        assert!(e.message.contains("fires first"), "{}", e.message);
        let e = build_err(
            "type: crankshaft\ncylinders: 2\nfiring_order: [1, 2]\ncrank_radius: 40 mm\nfiring_offsets: [0 deg, 800 deg]\n",
        );
        assert!(e.message.contains("outside the cycle"), "{}", e.message);
    }

    #[test]
    fn v8_firing_offsets_and_cross_plane_pins() {
        // Odd cylinders on bank 1 (-45 deg), even on bank 2 (+45 deg), pins shared by 2t-1, 2t.
        let yaml = "type: crankshaft\nlayout: v\ncylinders: 8\nbank_angle: 90 deg\n\
                    firing_order: [1, 2, 7, 3, 4, 5, 6, 8]\ncrank_radius: 45 mm\n";
        let mut b = build(yaml).unwrap();
        // Offsets: 1:0 2:90 3:270 4:360 5:450 6:540 7:180 8:630 deg.
        let at0 = throw_angles_deg(b.as_mut(), 8, 0.0);
        let offsets: Vec<f64> = at0.iter().map(|th| (720.0 - th) % 720.0).collect();
        assert_close(&offsets, &[0.0, 90.0, 270.0, 360.0, 450.0, 540.0, 180.0, 630.0], 1e-9);
        // Pin angle in the engine frame psi = th + alpha: equal for pin mates, and the four pins
        // 90 deg apart (cross-plane crank).
        let alpha = [-45.0, 45.0, -45.0, 45.0, -45.0, 45.0, -45.0, 45.0];
        let psi: Vec<f64> = at0.iter().zip(alpha).map(|(th, a)| (th + a).rem_euclid(360.0)).collect();
        for t in 0..4 {
            assert!((psi[2 * t] - psi[2 * t + 1]).abs() < 1e-9, "{psi:?}");
        }
        let mut pins: Vec<f64> = (0..4).map(|t| (psi[2 * t] - psi[0]).rem_euclid(360.0)).collect();
        pins.sort_by(f64::total_cmp);
        assert_close(&pins, &[0.0, 90.0, 180.0, 270.0], 1e-9);
    }

    #[test]
    fn v8_with_inconsistent_banks_says_how_to_fix() {
        // The same crank with the other bank numbering: cylinders 1 and 2 cannot share a pin
        // with the default banks; the message proposes the swapped banks, which then build.
        let yaml = "type: crankshaft\nlayout: v\ncylinders: 8\nbank_angle: 90 deg\n\
                    firing_order: [1, 8, 4, 3, 6, 5, 7, 2]\ncrank_radius: 45 mm\n";
        let e = build_err(yaml);
        assert_eq!(e.param.as_deref(), Some("firing_order"));
        assert!(e.message.contains("share throw 1"), "{}", e.message);
        let valid = e.valid.unwrap();
        assert!(valid.contains("cylinder_bank: [2, 1, 2, 1, 2, 1, 2, 1]"), "{valid}");
        build(&format!("{yaml}cylinder_bank: [2, 1, 2, 1, 2, 1, 2, 1]\n")).unwrap();
    }

    #[test]
    fn single_throw_splits_by_lever_rule() {
        let yaml = "type: crankshaft\ncylinders: 1\nfiring_order: [1]\ncrank_radius: 50 mm\n\
                    main_positions: [0 mm, 100 mm]\nthrow_positions: [25 mm]\n";
        let mut b = build(yaml).unwrap();
        let out = run(b.as_mut(), 33.0, &[[100.0, -1000.0]], 0.0);
        assert_close(&out("main_load[1]"), &[75.0, -750.0], 1e-12);
        assert_close(&out("main_load[2]"), &[25.0, -250.0], 1e-12);
        // Default geometry: midway, half each.
        let mut b = build("type: crankshaft\ncylinders: 1\nfiring_order: [1]\ncrank_radius: 50 mm\n").unwrap();
        let out = run(b.as_mut(), 33.0, &[[100.0, -1000.0]], 0.0);
        assert_close(&out("main_load[1]"), &[50.0, -500.0], 1e-12);
        assert_close(&out("main_load[2]"), &[50.0, -500.0], 1e-12);
        // Outside the mains (an overhung throw): all on the nearest main.
        let yaml = "type: crankshaft\ncylinders: 1\nfiring_order: [1]\ncrank_radius: 50 mm\n\
                    main_positions: [0 mm, 100 mm]\nthrow_positions: [-10 mm]\n";
        let mut b = build(yaml).unwrap();
        let out = run(b.as_mut(), 33.0, &[[100.0, -1000.0]], 0.0);
        assert_close(&out("main_load[1]"), &[100.0, -1000.0], 1e-12);
        assert_close(&out("main_load[2]"), &[0.0, 0.0], 1e-12);
    }

    #[test]
    fn lever_split_cases() {
        let mains = [0.0, 1.0, 3.0];
        assert_eq!(lever_split(&mains, 0.5), [(0, 0.5), (1, 0.5)]);
        assert_eq!(lever_split(&mains, 2.5), [(1, 0.25), (2, 0.75)]);
        assert_eq!(lever_split(&mains, 1.0), [(1, 1.0), (2, 0.0)]);
        assert_eq!(lever_split(&mains, 4.0), [(2, 1.0), (2, 0.0)]);
        assert_eq!(lever_split(&[0.0], 4.0), [(0, 1.0), (0, 0.0)]);
    }

    #[test]
    fn v_cylinder_force_is_rotated_into_the_engine_frame() {
        // A 90 deg V twin on one pin; cylinder 2 reaches TDC 90 deg after cylinder 1 (450 deg).
        let yaml = "type: crankshaft\nlayout: v\ncylinders: 2\nbank_angle: 90 deg\nfiring_order: [1, 2]\n\
                    firing_offsets: [0 deg, 450 deg]\ncrank_radius: 50 mm\n";
        let mut b = build(yaml).unwrap();
        // 1000 N along cylinder 1's axis (up, in its frame) is up and to the right in the engine
        // frame (bank 1 at -45 deg); split half and half.
        let out = run(b.as_mut(), 10.0, &[[0.0, 1000.0], [0.0, 0.0]], 0.0);
        let h = 1000.0 * 0.5f64.sqrt() / 2.0;
        assert_close(&out("main_load[1]"), &[h, h], 1e-9);
        assert_close(&out("main_load[2]"), &[h, h], 1e-9);
        // Even firing (360 deg apart) cannot share the pin.
        let e = build_err(
            "type: crankshaft\nlayout: v\ncylinders: 2\nbank_angle: 90 deg\nfiring_order: [1, 2]\ncrank_radius: 50 mm\n",
        );
        assert!(e.valid.unwrap().contains("90 deg"));
    }

    #[test]
    fn main_loads_sum_to_throw_forces_plus_centrifugal_at_every_angle() {
        let yaml = "type: crankshaft\ncylinders: 4\nfiring_order: [1, 3, 4, 2]\ncrank_radius: 45 mm\n\
                    main_positions: [0 mm, 90 mm, 190 mm, 280 mm, 400 mm]\n\
                    throw_positions: [40 mm, 150 mm, 230 mm, 420 mm]\n\
                    throw_unbalance: [0.02 kg.m, 0.01 kg.m, 0 kg.m, 0.015 kg.m]\n\
                    counterweights:\n  - {throw: 1, unbalance: 0.03 kg.m}\n  - {throw: 3, unbalance: 0.01 kg.m, angle_from_pin: 150 deg}\n";
        let mut b = build(yaml).unwrap();
        let unbalance = [
            [(0.02, 0.0), (0.03, PI)],
            [(0.01, 0.0), (0.0, 0.0)],
            [(0.01, 150f64.to_radians()), (0.0, 0.0)],
            [(0.015, 0.0), (0.0, 0.0)],
        ];
        for step in 0..144 {
            let theta = step as f64 * 5.0;
            let forces: Vec<[f64; 2]> =
                (0..4).map(|k| [300.0 * (k as f64 + theta.to_radians()).sin(), -2000.0 + 100.0 * k as f64]).collect();
            let out = run(b.as_mut(), theta, &forces, 0.0);
            let th = throw_angles_deg(b.as_mut(), 4, theta);
            let mut expected = [0.0, 0.0];
            for k in 0..4 {
                expected[0] += forces[k][0];
                expected[1] += forces[k][1];
                for (u, beta) in unbalance[k] {
                    let a = th[k].to_radians() + beta;
                    expected[0] += -u * SPEED * SPEED * a.sin();
                    expected[1] += u * SPEED * SPEED * a.cos();
                }
            }
            let mut sum = [0.0, 0.0];
            for j in 1..=5 {
                let l = out(&format!("main_load[{j}]"));
                sum[0] += l[0];
                sum[1] += l[1];
            }
            assert_close(&sum, &expected, 1e-9 * 5000.0);
        }
    }

    #[test]
    fn centrifugal_force_direction_and_counterweight_balance() {
        let base =
            "type: crankshaft\ncylinders: 1\nfiring_order: [1]\ncrank_radius: 50 mm\nthrow_unbalance: [0.01 kg.m]\n";
        let mut b = build(base).unwrap();
        // At th = 90 deg the pin points to -x: 0.01 * 150^2 = 225 N along -x.
        let out = run(b.as_mut(), 90.0, &[[0.0, 0.0]], 0.0);
        assert_close(&out("main_load[1]"), &[-112.5, 0.0], 1e-9);
        let mut b = build(&format!("{base}counterweights: [{{throw: 1, unbalance: 0.01 kg.m}}]\n")).unwrap();
        let out = run(b.as_mut(), 90.0, &[[0.0, 0.0]], 0.0);
        assert_close(&out("main_load[1]"), &[0.0, 0.0], 1e-9);
    }

    #[test]
    fn drive_torque_of_a_known_mechanism_torque() {
        let mut b = build("type: crankshaft\ncylinders: 1\nfiring_order: [1]\ncrank_radius: 50 mm\n").unwrap();
        // th = 90 deg: pin at (-r, 0); the rod pushes it down with 1000 N: 50 N.m driving.
        let out = run(b.as_mut(), 90.0, &[[0.0, -1000.0]], 10.0);
        assert!((out("mechanism_torque")[0] - 50.0).abs() < 1e-9);
        assert!((out("drive_torque")[0] - (10.0 - 50.0)).abs() < 1e-9);
        // A purely radial force makes no torque; a tangential one at TDC does: pin at (0, r),
        // force (-F, 0) turns the crank counterclockwise.
        let out = run(b.as_mut(), 0.0, &[[-200.0, -5000.0]], 0.0);
        assert!((out("mechanism_torque")[0] - 10.0).abs() < 1e-9);
        assert!((pin_torque(0.05, 0.3, [0.0, 0.0])).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_specs() {
        let base = "type: crankshaft\ncrank_radius: 45 mm\n";
        for (yaml, param, needle) in [
            ("cylinders: 4\nfiring_order: [1, 3, 3, 2]\n", "firing_order", "appears more than once"),
            ("cylinders: 4\nfiring_order: [1, 3, 5, 2]\n", "firing_order", "does not exist"),
            ("cylinders: 4\nfiring_order: [1, 3, 2]\n", "firing_order", "lists 3 cylinders"),
            ("cylinders: 2\nfiring_order: [1, 2]\nbank_angle: 60 deg\n", "bank_angle", "only for layout"),
            ("layout: v\ncylinders: 2\nfiring_order: [1, 2]\n", "bank_angle", "needs"),
            ("cylinders: 2\nfiring_order: [1, 2]\nmain_positions: [0, 2, 1]\n", "main_positions", "not beyond"),
            ("cylinders: 2\nfiring_order: [1, 2]\nmain_bearings: 2\n", "throw_positions", "needs 3 mains"),
            ("cylinders: 2\nfiring_order: [1, 2]\nthrow_unbalance: [0.1, -0.1]\n", "throw_unbalance", "throw 2"),
            (
                "cylinders: 2\nfiring_order: [1, 2]\ncounterweights: [{throw: 3, unbalance: 0.1}]\n",
                "counterweights",
                "does not exist",
            ),
            (
                "cylinders: 2\nfiring_order: [1, 2]\ncylinder_throw: [1, 3]\n",
                "cylinder_throw",
                "throw 2 carries no cylinder",
            ),
            ("cylinders: 0\nfiring_order: []\n", "cylinders", "at least 1"),
            // Sizes of port arrays and mains are bounded before anything is allocated.
            ("cylinders: 4000000000\nfiring_order: [1]\n", "cylinders", "more than 256"),
            ("cylinders: 1\nfiring_order: [1]\nmain_bearings: 4000000000\n", "main_bearings", "main bearings"),
            ("cylinders: 2\nfiring_order: [1, 2]\ncylinder_throw: [1, 4000000000]\n", "cylinder_throw", "throw 2 carries"),
        ] {
            let e = build_err(&format!("{base}{yaml}"));
            assert_eq!(e.param.as_deref(), Some(param), "{yaml}: {e:?}");
            assert!(e.message.contains(needle), "{yaml}: {}", e.message);
            assert!(e.valid.is_some(), "{yaml}");
        }
        let e = build_err("type: crankshaft\ncylinders: 4\nfiring_order: [1, 3, 3, 2]\ncrank_radius: 45 mm\n");
        assert!(e.valid.unwrap().contains("[1, 2, 3, 4]"));
        let e = build_err("type: crankshaft\ncylinders: 1\nfiring_order: [1]\ncrank_radius: -45 mm\n");
        assert_eq!(e.param.as_deref(), Some("crank_radius"));
    }

    #[test]
    fn wrap_pi_range() {
        assert!((wrap_pi(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_pi(-0.5) + 0.5).abs() < 1e-15);
        assert!((wrap_pi(2.0 * PI + 0.25) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn schema_lists_the_parameters() {
        let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
        let text = serde_json::to_string(&schema).unwrap();
        assert!(text.contains("\"firing_order\""), "{text}");
        assert!(text.contains("\"counterweights\""), "{text}");
        assert!(text.contains("\"crank_radius\""), "{text}");
    }
}
