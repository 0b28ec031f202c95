//! Camshaft block (`type: camshaft`): the camshaft driven from the crankshaft through a gear,
//! chain or belt drive. It hands the cam angle and speed to the `valve_train` blocks, collects
//! their torques on its summing input `cam_torque`, and refers them to the crankshaft with the
//! drive's losses.
//!
//! - Kinematics: `cam_angle = (ratio * crank_angle + phase_offset) mod 2 pi`,
//!   `cam_speed = ratio * crank_speed`, with the drive ratio (cam speed / crank speed; 0.5 for
//!   four strokes). `ratio * cycle` must be a whole number of cam revolutions, so the cam
//!   repeats with the engine cycle.
//! - Loads: the drive transmits the summed cam torque `T_c` with efficiency `eta`: the crank
//!   supplies `T = ratio T_c / eta` while it drives the cam (`T_c omega_c >= 0`) and receives
//!   `ratio T_c eta` while the cam drives it back (valve springs closing). The drive loss
//!   `friction_power = T omega - T_c omega_c >= 0` (group valvetrain). `drag_torque = T` is
//!   the whole torque the crankshaft supplies to the camshaft (spring, inertia and friction
//!   torques of the valve train plus the drive loss): connect it to the crankshaft's summing
//!   `drag_torque`. Over a cycle its mean times the crank speed is the valve train's friction
//!   power plus the drive loss (the spring and inertia torques average out).
//!
//! - Bearing loads: with `bearings`, the cam loads of the valve trains (`valve_train` output
//!   `cam_load`, engine frame) come in on `lobe_load[k]` and each is split between the two
//!   camshaft bearings around its lobe by the lever rule (the shaft cut at every bearing:
//!   statically determinate, as the crankshaft's mains); `bearing_load[j]` is the force the
//!   journal exerts on bearing `j`'s shell, so the bearing loads add up to the lobe loads.
//!
//! Camshaft bearings are `journal_bearing` blocks with `load` from `bearing_load[j]` and
//! `journal_speed` from `cam_speed`.

use std::f64::consts::PI;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_positive, require_range, show, Block, BlockError, BlockSpec, BuildContext, BuildError, FrictionGroup,
    Inputs, Interface, OutputPhase, Outputs, Quantity, StepContext,
};
use crate::blocks::crankshaft::lever_split;
use crate::units::{Angle, Length, Ratio};

fn default_drive_ratio() -> Ratio {
    Ratio(0.5)
}

fn default_drive_efficiency() -> Ratio {
    Ratio(1.0)
}

/// A camshaft driven from the crankshaft.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CamshaftSpec {
    /// Drive ratio: cam speed / crank speed (0.5 for a four-stroke engine). Default 0.5.
    #[serde(default = "default_drive_ratio")]
    pub drive_ratio: Ratio,
    /// Efficiency of the cam drive in (0, 1]; the loss is this block's friction power. Default 1
    /// (no loss); gear and chain drives run at about 0.97 to 0.99.
    #[serde(default = "default_drive_efficiency")]
    pub drive_efficiency: Ratio,
    /// Cam angle at crank angle 0 (firing TDC of the first cylinder in the firing order).
    /// Default 0.
    #[serde(default)]
    pub phase_offset: Angle,
    /// Camshaft bearings and lobes along the shaft, for the bearing loads. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bearings: Option<CamshaftBearingsSpec>,
}

/// Axial positions of the camshaft bearings and of the lobes whose loads they carry.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CamshaftBearingsSpec {
    /// Axial position of every bearing, strictly increasing (only ratios matter).
    pub bearing_positions: Vec<Length>,
    /// Axial position of every lobe, in the order of the `lobe_load[k]` inputs.
    pub lobe_positions: Vec<Length>,
}

crate::ports! {
    inputs {
        crank_speed: input(Quantity::AngularVelocity, "crankshaft angular velocity (crankshaft `speed`)"),
        crank_angle: input(Quantity::Angle, "cycle crank angle (crankshaft `angle`), 0 at firing TDC of the first cylinder"),
        cam_torque: summing(Quantity::Torque, "torques the valve trains take from the camshaft, in the direction of rotation (summed)"),
        lobe_load: optional(Quantity::ForceVector, 0.0, "force on lobe k (a valve train's `cam_load`), engine frame; open: no load (with `bearings`)").array(),
    }
    outputs {
        cam_angle: output(Quantity::Angle, "cam angle, drive_ratio * crank_angle + phase_offset, in [0, 2 pi)"),
        cam_speed: output(Quantity::AngularVelocity, "camshaft angular velocity, drive_ratio * crank_speed"),
        friction_power: friction_power("loss of the cam drive: drag_torque * crank_speed - cam_torque * cam_speed"),
        drag_torque: output(Quantity::Torque, "torque the crankshaft supplies to drive the camshaft (valve train torques and drive loss)"),
        total_cam_torque: diagnostic(Quantity::Torque, "the summed cam_torque input"),
        bearing_load: output(Quantity::ForceVector, "force the journal exerts on camshaft bearing j's shell, engine frame (with `bearings`)").array(),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "camshaft",
    summary:
        "Camshaft driven from the crankshaft: cam angle and speed, cam torques referred to the crank with drive losses",
    sources: "kinematic drive ratio; drive efficiency; cam torque of the valve trains (004 eq 10)",
    fidelities: &[],
    default_group: Some(FrictionGroup::Valvetrain),
    ports: PORTS,
    example: "type: camshaft\ndrive_ratio: 0.5\n",
    schema,
    roles: crate::block::Roles { teardown: crate::block::Teardown::WithHead, ..crate::block::Roles::PLAIN },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <CamshaftSpec as JsonSchema>::json_schema(g)
}

#[typetag::serde(name = "camshaft")]
impl BlockSpec for CamshaftSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let ratio = require_positive("drive_ratio", self.drive_ratio.si())?;
        let efficiency = require_range("drive_efficiency", self.drive_efficiency.si(), 0.0, 1.0)?;
        if efficiency <= 0.0 {
            return Err(BuildError::param("drive_efficiency", "must be above 0").valid("a value in (0, 1]"));
        }
        let phase = self.phase_offset.si();
        if !phase.is_finite() {
            return Err(BuildError::param("phase_offset", "must be finite").valid("an angle, e.g. 0 deg"));
        }
        // The cam must turn a whole number of revolutions per engine cycle.
        let revolutions = ratio * ctx.strokes as f64 / 2.0;
        if (revolutions - revolutions.round()).abs() > 1e-9 || revolutions.round() < 1.0 {
            return Err(BuildError::param(
                "drive_ratio",
                format!(
                    "the cam would turn {} revolutions per {}-stroke cycle: it must turn a whole number so it repeats \
                     with the cycle",
                    show(revolutions),
                    ctx.strokes
                ),
            )
            .valid(format!("a ratio k * 2 / {} for a whole k >= 1 (0.5 for four strokes)", ctx.strokes)));
        }
        let (bearings, lobes) = match &self.bearings {
            None => (Vec::new(), Vec::new()),
            Some(b) => {
                let bearings: Vec<f64> = b.bearing_positions.iter().map(|p| p.si()).collect();
                let lobes: Vec<f64> = b.lobe_positions.iter().map(|p| p.si()).collect();
                if bearings.is_empty()
                    || bearings.windows(2).any(|w| w[1] <= w[0])
                    || bearings.iter().any(|p| !p.is_finite())
                {
                    return Err(BuildError::param("bearings.bearing_positions", "must be strictly increasing")
                        .valid("at least one axial position, increasing along the shaft"));
                }
                if lobes.is_empty() || lobes.iter().any(|p| !p.is_finite()) {
                    return Err(BuildError::param("bearings.lobe_positions", "needs a finite position per lobe")
                        .valid("one axial position per valve train connected to lobe_load[k]"));
                }
                (bearings, lobes)
            }
        };
        let (n_bearings, n_lobes) = (bearings.len(), lobes.len());
        let mut interface = Interface::from_table_named(&PORTS, |name| match name {
            "lobe_load" => n_lobes,
            "bearing_load" => n_bearings,
            _ => 0,
        })
        .section_named("kinematics", &["cam_angle", "cam_speed"], &["crank_speed", "crank_angle"])
        .section_named(
            "loads",
            &["friction_power", "drag_torque", "total_cam_torque"],
            &["cam_torque", "crank_speed"],
        );
        if n_bearings > 0 {
            interface = interface.section_named("bearings", &["bearing_load[]"], &["lobe_load[]"]);
        }
        let in_lobe_load: Vec<usize> =
            (1..=n_lobes).map(|k| interface.input_named(&format!("lobe_load[{k}]"))).collect();
        let out_bearing_load: Vec<usize> =
            (1..=n_bearings).map(|j| interface.output_named(&format!("bearing_load[{j}]"))).collect();
        let shares: Vec<[(usize, f64); 2]> = lobes.iter().map(|&z| lever_split(&bearings, z)).collect();
        Ok(Box::new(Camshaft {
            ratio,
            efficiency,
            phase,
            in_crank_speed: interface.input_named("crank_speed"),
            in_crank_angle: interface.input_named("crank_angle"),
            in_cam_torque: interface.input_named("cam_torque"),
            out_cam_angle: interface.output_named("cam_angle"),
            out_cam_speed: interface.output_named("cam_speed"),
            out_friction_power: interface.output_named("friction_power"),
            out_drag_torque: interface.output_named("drag_torque"),
            out_total_cam_torque: interface.output_named("total_cam_torque"),
            in_lobe_load,
            out_bearing_load,
            shares,
            bearing_loads: vec![[0.0; 2]; n_bearings],
            interface,
        }))
    }
}

/// Torque (N.m) the crankshaft supplies to a camshaft loaded by `cam_torque` (in its direction
/// of rotation) through a drive of ratio `ratio` and efficiency `efficiency`: `ratio T / eta`
/// while the crank drives the cam (`T * cam_speed >= 0`), `ratio T eta` while the cam drives the
/// crank.
pub fn crank_drive_torque(cam_torque: f64, cam_speed: f64, ratio: f64, efficiency: f64) -> f64 {
    if cam_torque * cam_speed >= 0.0 {
        ratio * cam_torque / efficiency
    } else {
        ratio * cam_torque * efficiency
    }
}

/// The built camshaft.
struct Camshaft {
    interface: Interface,
    ratio: f64,
    efficiency: f64,
    phase: f64,
    in_crank_speed: usize,
    in_crank_angle: usize,
    in_cam_torque: usize,
    out_cam_angle: usize,
    out_cam_speed: usize,
    out_friction_power: usize,
    out_drag_torque: usize,
    out_total_cam_torque: usize,
    in_lobe_load: Vec<usize>,
    out_bearing_load: Vec<usize>,
    /// Per lobe: the two bearings that carry it and their shares.
    shares: Vec<[(usize, f64); 2]>,
    /// The bearing loads being summed (kept to spare the step an allocation).
    bearing_loads: Vec<[f64; 2]>,
}

impl Block for Camshaft {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    /// For master/slave phasing: the cam angle is the crank angle scaled by the drive ratio
    /// (modulo a revolution), the cam speed is constant as the crankshaft's prescribed speed is.
    fn output_phases(&self) -> Vec<OutputPhase> {
        let mut phases = vec![OutputPhase::Derived; self.interface.outputs.len()];
        phases[self.out_cam_angle] =
            OutputPhase::ScaledAngle { input: self.in_crank_angle, ratio: self.ratio, period: 2.0 * PI };
        phases[self.out_cam_speed] = OutputPhase::Invariant;
        phases
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::Valvetrain)
    }

    fn compute(
        &mut self,
        section: usize,
        _ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let crank_speed = inputs.get(self.in_crank_speed);
        let cam_speed = self.ratio * crank_speed;
        if section == 0 {
            let angle = (self.ratio * inputs.get(self.in_crank_angle) + self.phase).rem_euclid(2.0 * PI);
            outputs.set(self.out_cam_angle, if angle >= 2.0 * PI { 0.0 } else { angle });
            outputs.set(self.out_cam_speed, cam_speed);
        } else if section == 2 {
            let loads = &mut self.bearing_loads;
            loads.fill([0.0; 2]);
            for (k, split) in self.shares.iter().enumerate() {
                let f = inputs.vector(self.in_lobe_load[k]);
                for &(j, w) in split {
                    loads[j][0] += w * f[0];
                    loads[j][1] += w * f[1];
                }
            }
            for (&o, &l) in self.out_bearing_load.iter().zip(loads.iter()) {
                outputs.set_vector(o, l);
            }
        } else {
            let cam_torque = inputs.get(self.in_cam_torque);
            let drag_torque = crank_drive_torque(cam_torque, cam_speed, self.ratio, self.efficiency);
            // Exactly zero without a loss, never a rounding residue below it.
            let loss = (drag_torque * crank_speed - cam_torque * cam_speed).max(0.0);
            outputs.set(self.out_friction_power, if self.efficiency == 1.0 { 0.0 } else { loss });
            outputs.set(self.out_drag_torque, drag_torque);
            outputs.set(self.out_total_cam_torque, cam_torque);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{compute_once, step_context as step, TestBuild};

    fn build(yaml: &str, strokes: u32) -> Result<Box<dyn Block>, BuildError> {
        TestBuild::new(yaml).name("cams").speed(200.0).strokes(strokes).try_build()
    }

    /// Every section once, no states.
    fn run(block: &mut dyn Block, ctx: &StepContext, inputs: &[f64]) -> Vec<f64> {
        compute_once(block, ctx, &[], inputs)
    }

    #[test]
    fn lobe_loads_split_between_the_bearings_by_the_lever_rule() {
        let yaml = "type: camshaft\nbearings: { bearing_positions: [0 mm, 100 mm, 200 mm], lobe_positions: [25 mm, 150 mm, 250 mm] }\n";
        let mut b = build(yaml, 4).unwrap();
        assert_eq!(b.interface().sections.len(), 3);
        // inputs: crank_speed, crank_angle, cam_torque, lobe_load[1..3] (vectors)
        let f = [[100.0, -1000.0], [0.0, -2000.0], [50.0, -400.0]];
        let mut inputs = vec![200.0, 0.0, 0.0];
        for v in f {
            inputs.extend(v);
        }
        let out = run(b.as_mut(), &step(200.0), &inputs);
        // outputs: cam_angle, cam_speed, friction_power, drag_torque, total_cam_torque, bearing_load[1..3]
        let load = |j: usize| [out[5 + 2 * j], out[6 + 2 * j]];
        // Lobe 1 at a quarter of span 1, lobe 2 mid span 2, lobe 3 beyond the last bearing.
        let expected = [
            [0.75 * f[0][0], 0.75 * f[0][1]],
            [0.25 * f[0][0] + 0.5 * f[1][0], 0.25 * f[0][1] + 0.5 * f[1][1]],
            [0.5 * f[1][0] + f[2][0], 0.5 * f[1][1] + f[2][1]],
        ];
        for j in 0..3 {
            for c in 0..2 {
                assert!((load(j)[c] - expected[j][c]).abs() < 1e-9, "bearing {j}: {:?} vs {:?}", load(j), expected[j]);
            }
        }
        let err = build("type: camshaft\nbearings: { bearing_positions: [1 mm, 0 mm], lobe_positions: [0 mm] }\n", 4)
            .err()
            .unwrap();
        assert_eq!(err.param.as_deref(), Some("bearings.bearing_positions"));
    }

    #[test]
    fn example_kinematics_and_sections() {
        let mut b = build(TYPE.example, 4).unwrap();
        assert_eq!(b.default_group(), Some(FrictionGroup::Valvetrain));
        let iface = b.interface().clone();
        assert_eq!(iface.sections.len(), 2);
        // The cam angle does not wait for the cam torque: no algebraic loop with the valves.
        assert!(!iface.sections[0].reads.contains(&iface.input(IN.cam_torque)));
        // inputs: crank_speed, crank_angle, cam_torque
        let out = run(b.as_mut(), &step(200.0), &[200.0, 3.0 * PI, 12.0]);
        assert!((out[0] - 1.5 * PI).abs() < 1e-15);
        assert_eq!(out[1], 100.0);
        assert_eq!(out[2], 0.0);
        assert_eq!(out[3], 6.0);
        assert_eq!(out[4], 12.0);
        // The angle wraps into [0, 2 pi).
        let out = run(b.as_mut(), &step(200.0), &[200.0, 4.0 * PI - 1e-12, 0.0]);
        assert!(out[0] < 2.0 * PI && out[0] >= 0.0);
    }

    #[test]
    fn drive_losses_conserve_energy() {
        let mut b =
            build("type: camshaft\ndrive_ratio: 0.5\ndrive_efficiency: 0.98\nphase_offset: 10 deg\n", 4).unwrap();
        let crank_speed = 300.0;
        for cam_torque in [15.0, -8.0, 0.0] {
            let out = run(b.as_mut(), &step(crank_speed), &[crank_speed, 0.0, cam_torque]);
            assert!((out[0] - 10f64.to_radians()).abs() < 1e-15);
            let (loss, drag) = (out[2], out[3]);
            assert!(loss >= 0.0);
            // Power in at the crank = power to the valves + loss.
            assert!((drag * crank_speed - (cam_torque * 150.0 + loss)).abs() < 1e-9, "{cam_torque}");
            let expected =
                if cam_torque >= 0.0 { cam_torque * 150.0 * (1.0 / 0.98 - 1.0) } else { -cam_torque * 150.0 * 0.02 };
            assert!((loss - expected).abs() < 1e-9, "{cam_torque}: {loss} {expected}");
        }
    }

    #[test]
    fn rejects_bad_parameters() {
        let e = build("type: camshaft\ndrive_ratio: 0.3\n", 4).err().unwrap();
        assert_eq!(e.param.as_deref(), Some("drive_ratio"));
        assert!(build("type: camshaft\ndrive_ratio: 1\n", 2).is_ok());
        assert!(build("type: camshaft\ndrive_ratio: 1\n", 4).is_ok());
        let e = build("type: camshaft\ndrive_ratio: -0.5\n", 4).err().unwrap();
        assert_eq!(e.param.as_deref(), Some("drive_ratio"));
        let e = build("type: camshaft\ndrive_efficiency: 1.2\n", 4).err().unwrap();
        assert_eq!(e.param.as_deref(), Some("drive_efficiency"));
        let e = build("type: camshaft\ndrive_efficiency: 0\n", 4).err().unwrap();
        assert_eq!(e.param.as_deref(), Some("drive_efficiency"));
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>("type: camshaft\nratio: 0.5\n").is_err());
    }
}
