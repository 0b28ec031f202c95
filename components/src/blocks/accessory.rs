//! Accessory block (`type: accessory`): an alternator, fan, air compressor, balance shaft or any
//! other part driven from the crankshaft whose drive power is known as a function of its own
//! speed, from a supplier's data or a fit.
//!
//! The accessory turns at `drive_ratio * crank_speed`. Its shaft power is either a speed
//! polynomial `P = sum_k a_k n^k` (n the accessory's speed in the unit the coefficients were
//! fitted in, `speed_unit`) or a power-against-speed table, interpolated linearly and clamped to
//! its end values outside its range (with a warning, once). The crankshaft supplies `P /
//! drive_efficiency` (`friction_power`, >= 0) through `drag_torque = friction_power /
//! crank_speed`. A polynomial that turns negative at some speed is clamped to 0 there, with a
//! warning; an accessory at rest takes no power. Default group `auxiliaries`.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::driven::{self, one, table_param, Drive, Driven, DrivenPorts, Shaft, ShaftLoad, WarnOnce};
use crate::block::{show, Block, BlockError, BlockSpec, BlockType, BlockWarning, BuildContext, BuildError, Quantity};
use crate::physics::pumps::polynomial;
use crate::physics::tables2d::Table1d;
use crate::units::{AngularVelocity, Power, Ratio};

/// What the accessory is: a label for the model and the resolved form (the physics is the same).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum AccessoryKind {
    /// Alternator (generator).
    Alternator,
    /// Engine cooling fan.
    Fan,
    /// Air compressor (brakes, suspension).
    AirCompressor,
    /// Balance (balancer) shaft.
    BalanceShaft,
    /// Anything else driven from the crankshaft.
    #[default]
    Other,
}

/// The unit of the accessory speed that polynomial coefficients are written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub enum SpeedUnit {
    /// Radians per second.
    #[serde(rename = "rad/s")]
    RadPerS,
    /// Revolutions per minute.
    #[serde(rename = "rpm")]
    Rpm,
    /// Revolutions per second.
    #[serde(rename = "rev/s")]
    RevPerS,
}

impl SpeedUnit {
    /// A speed in rad/s expressed in this unit.
    pub fn from_rad_per_s(self, speed: f64) -> f64 {
        match self {
            SpeedUnit::RadPerS => speed,
            SpeedUnit::Rpm => speed * 60.0 / (2.0 * std::f64::consts::PI),
            SpeedUnit::RevPerS => speed / (2.0 * std::f64::consts::PI),
        }
    }
}

/// Shaft power as a polynomial in the accessory's own speed.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PowerPolynomialSpec {
    /// The unit of the speed n the coefficients are written for: `rad/s`, `rpm` or `rev/s`.
    pub speed_unit: SpeedUnit,
    /// Coefficients a_0, a_1, ... of `P [W] = sum_k a_k n^k` (a_k in W per speed_unit^k), at
    /// least one, all finite.
    pub coefficients: Vec<f64>,
}

/// Shaft power against the accessory's own speed, from supplier data.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PowerTableSpec {
    /// Accessory speeds, >= 0 and strictly increasing (`[1000 rpm, 3000 rpm, 6000 rpm]`).
    pub speeds: Vec<AngularVelocity>,
    /// Shaft power at each speed, >= 0 (`[120 W, 450 W, 1.1 kW]`).
    pub powers: Vec<Power>,
}

/// An accessory driven from the crankshaft. Give its power as exactly one of
/// `power_polynomial` or `power_table`.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AccessorySpec {
    /// What the accessory is: `alternator`, `fan`, `air_compressor`, `balance_shaft` or `other`
    /// (default); a label only.
    #[serde(default)]
    pub kind: AccessoryKind,
    /// Accessory speed / crank speed (> 0): the pulley or gear ratio (a balance shaft of a
    /// four-cylinder engine: 2).
    pub drive_ratio: Ratio,
    /// Efficiency of the drive (belt, gears), in (0, 1]; the crankshaft supplies shaft power /
    /// efficiency. Default 1.
    #[serde(default = "one")]
    pub drive_efficiency: Ratio,
    /// Shaft power as a polynomial in the accessory speed (give this or `power_table`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub power_polynomial: Option<PowerPolynomialSpec>,
    /// Shaft power against the accessory speed, linear between points and clamped outside
    /// with a warning (give this or `power_polynomial`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub power_table: Option<PowerTableSpec>,
}

crate::ports! {
    inputs {
        crank_speed: input(Quantity::AngularVelocity, "crankshaft speed, rad/s (the accessory turns at drive_ratio times it)"),
    }
    outputs {
        friction_power: friction_power("power taken from the crankshaft: accessory shaft power / drive_efficiency, W, >= 0"),
        drag_torque: output(Quantity::Torque, "friction_power / crank_speed: the torque the crankshaft supplies to drive the accessory"),
        accessory_speed: diagnostic(Quantity::AngularVelocity, "accessory speed, drive_ratio * crank_speed"),
        accessory_power: diagnostic(Quantity::Power, "shaft power at the accessory (before the drive)"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = driven::block_type(
    "accessory",
    "Belt- or gear-driven accessory (alternator, fan, compressor, balance shaft): power from a speed polynomial or table",
    "supplier data or fits in the accessory's own speed (000 ch 6: accessory losses come from producers' data)",
    PORTS,
    "type: accessory\nkind: alternator\ndrive_ratio: 2.8\ndrive_efficiency: 0.95\npower_table:\n  \
     speeds: [1500 rpm, 4000 rpm, 8000 rpm]\n  powers: [150 W, 300 W, 600 W]\n",
    driven::schema::<AccessorySpec>,
);

/// The shaft power law of a built accessory.
#[derive(Clone, Debug)]
enum PowerLaw {
    Polynomial { speed_unit: SpeedUnit, coefficients: Vec<f64> },
    Table(Table1d),
}

#[typetag::serde(name = "accessory")]
impl BlockSpec for AccessorySpec {
    fn build(&self, _ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let drive = Drive::new(self.drive_ratio, self.drive_efficiency)?;
        let law = match (&self.power_polynomial, &self.power_table) {
            (Some(p), None) => {
                if p.coefficients.is_empty() {
                    return Err(BuildError::param("power_polynomial.coefficients", "no coefficients given")
                        .valid("a list a_0, a_1, ... of at least one number"));
                }
                if let Some((k, a)) = p.coefficients.iter().enumerate().find(|(_, a)| !a.is_finite()) {
                    return Err(BuildError::param(
                        "power_polynomial.coefficients",
                        format!("coefficient a_{k} is not finite: {a}"),
                    ));
                }
                PowerLaw::Polynomial { speed_unit: p.speed_unit, coefficients: p.coefficients.clone() }
            }
            (None, Some(t)) => {
                let speeds: Vec<f64> = t.speeds.iter().map(|s| s.si()).collect();
                let powers: Vec<f64> = t.powers.iter().map(|p| p.si()).collect();
                if speeds.first().is_some_and(|&s| s < 0.0) {
                    return Err(BuildError::param(
                        "power_table.speeds",
                        format!("speeds must not be negative, got {} rad/s", show(speeds[0])),
                    )
                    .valid("accessory speeds >= 0, strictly increasing"));
                }
                if let Some(p) = powers.iter().find(|p| **p < 0.0) {
                    return Err(BuildError::param(
                        "power_table.powers",
                        format!("powers must not be negative, got {} W", show(*p)),
                    )
                    .valid("shaft powers >= 0"));
                }
                let table = Table1d::new(speeds, powers)
                    .map_err(|e| table_param("power_table", &e, "speeds", "speeds", "powers"))?;
                PowerLaw::Table(table)
            }
            (Some(_), Some(_)) => {
                return Err(BuildError::param("power_table", "both power_polynomial and power_table are given")
                    .valid("exactly one of power_polynomial or power_table"))
            }
            (None, None) => {
                return Err(BuildError::param("power_table", "no power law given").valid(
                    "exactly one of power_polynomial (speed_unit, coefficients) or power_table (speeds, powers)",
                ))
            }
        };
        Ok(Driven::boxed(
            drive,
            Accessory { law, range_warning: WarnOnce::default(), negative_warning: WarnOnce::default() },
        ))
    }
}

/// The shaft-power model of a built accessory.
struct Accessory {
    law: PowerLaw,
    range_warning: WarnOnce,
    negative_warning: WarnOnce,
}

impl Accessory {
    /// Shaft power (W, >= 0) at accessory speed `speed` (rad/s; its magnitude is used).
    fn power_at(&mut self, speed: f64) -> f64 {
        let n = speed.abs();
        if n == 0.0 {
            return 0.0;
        }
        let rpm = |w: f64| w * 60.0 / (2.0 * std::f64::consts::PI);
        let power = match &self.law {
            PowerLaw::Polynomial { speed_unit, coefficients } => polynomial(coefficients, speed_unit.from_rad_per_s(n)),
            PowerLaw::Table(table) => {
                let lookup = table.eval(n);
                if lookup.clamped {
                    let (lo, hi) = table.range();
                    self.range_warning.warn(|| {
                        format!(
                            "power_table: accessory speed {:.0} rpm lies outside the table ({:.0}-{:.0} rpm): the \
                             power is taken at the nearest end",
                            rpm(n),
                            rpm(lo),
                            rpm(hi)
                        )
                    });
                }
                lookup.value
            }
        };
        if power < 0.0 {
            self.negative_warning.warn(|| {
                format!(
                    "power_polynomial: the polynomial gives {} W at accessory speed {:.0} rpm; a driven accessory \
                     takes no negative power, so 0 is used",
                    show(power),
                    rpm(n)
                )
            });
            0.0
        } else {
            power
        }
    }
}

impl ShaftLoad for Accessory {
    const PORTS: DrivenPorts = DrivenPorts {
        table: PORTS,
        crank_speed: IN.crank_speed,
        friction_power: OUT.friction_power,
        drag_torque: OUT.drag_torque,
        speed: OUT.accessory_speed,
    };

    fn shaft_power(&mut self, shaft: &mut Shaft<'_, '_>) -> Result<f64, BlockError> {
        let shaft_power = self.power_at(shaft.speed);
        shaft.set(OUT.accessory_power, shaft_power);
        Ok(shaft_power)
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        let mut warnings = self.range_warning.take();
        warnings.extend(self.negative_warning.take());
        warnings
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::driven::tests::{check_catalogue, check_energy, rel, rpm};
    use crate::test_support::{evaluate_at, operating_point, Evaluated, TestBuild};

    const P: DrivenPorts = <Accessory as ShaftLoad>::PORTS;

    /// Evaluate at crank speed `crank` (rad/s).
    fn at(block: &mut Box<dyn Block>, crank: f64) -> Evaluated {
        evaluate_at(block.as_mut(), operating_point(crank), &[crank]).unwrap()
    }

    #[test]
    fn example_builds_runs_and_round_trips() {
        check_catalogue(&TYPE, &P, &TestBuild::new(TYPE.example), operating_point(rpm(2000.0)));
    }

    #[test]
    fn table_interpolates_in_accessory_speed_through_the_drive() {
        let mut alternator = TestBuild::new(TYPE.example).build();
        // Crank 1000 rpm * 2.8 = 2800 rpm at the alternator, between (1500 rpm, 150 W) and
        // (4000 rpm, 300 W): 150 + 150 * 1300 / 2500 = 228 W; the crankshaft supplies
        // 228 / 0.95 = 240 W, a drag torque of 240 / 104.720 = 2.29183 N.m.
        let v = at(&mut alternator, rpm(1000.0));
        check_energy(&v, &P, rpm(1000.0));
        assert!(rel(v.get(OUT.accessory_speed), rpm(2800.0)) < 1e-14);
        assert!(rel(v.get(OUT.accessory_power), 228.0) < 1e-12);
        assert!(rel(v.get(OUT.friction_power), 240.0) < 1e-12);
        assert!(rel(v.get(OUT.drag_torque), 2.291831) < 1e-6);
        assert!(alternator.take_warnings().is_empty());
    }

    #[test]
    fn table_clamps_outside_its_range_and_warns_once() {
        let mut alternator = TestBuild::new(TYPE.example).build();
        // Crank 4000 rpm: 11200 rpm at the alternator, above the table's 8000 rpm: 600 W.
        let v = at(&mut alternator, rpm(4000.0));
        check_energy(&v, &P, rpm(4000.0));
        assert_eq!(v.get(OUT.accessory_power), 600.0);
        // Crank 300 rpm: 840 rpm, below 1500 rpm: 150 W.
        let v = at(&mut alternator, rpm(300.0));
        assert_eq!(v.get(OUT.accessory_power), 150.0);
        let w = alternator.take_warnings();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].message.contains("11200 rpm") && w[0].message.contains("1500-8000 rpm"), "{}", w[0].message);
        at(&mut alternator, rpm(5000.0));
        assert!(alternator.take_warnings().is_empty());
        // At rest: no power, no drag, no warning.
        let v = at(&mut alternator, 0.0);
        assert_eq!((v.get(OUT.friction_power), v.get(OUT.drag_torque)), (0.0, 0.0));
    }

    #[test]
    fn polynomial_in_the_accessory_speed() {
        // Balance shaft at twice crank speed: crank 1500 rpm -> 3000 rpm.
        // 50 + 0.02 * 3000 + 1e-5 * 3000^2 = 50 + 60 + 90 = 200 W at the shaft, 200 / 0.8 = 250 W.
        let yaml = "type: accessory\nkind: balance_shaft\ndrive_ratio: 2\ndrive_efficiency: 0.8\n\
                    power_polynomial:\n  speed_unit: rpm\n  coefficients: [50, 0.02, 1.0e-5]\n";
        let mut shaft = TestBuild::new(yaml).build();
        let v = at(&mut shaft, rpm(1500.0));
        check_energy(&v, &P, rpm(1500.0));
        assert!(rel(v.get(OUT.accessory_power), 200.0) < 1e-12);
        assert!(rel(v.get(OUT.friction_power), 250.0) < 1e-12);
        // The same polynomial written per rad/s: a_k (60 / 2 pi)^k.
        let c = 60.0 / (2.0 * std::f64::consts::PI);
        let yaml_si = format!(
            "type: accessory\ndrive_ratio: 2\ndrive_efficiency: 0.8\npower_polynomial:\n  speed_unit: rad/s\n  \
             coefficients: [50, {}, {}]\n",
            0.02 * c,
            1e-5 * c * c
        );
        let mut same = TestBuild::new(&yaml_si).build();
        let v2 = at(&mut same, rpm(1500.0));
        assert!(rel(v2.get(OUT.friction_power), 250.0) < 1e-12);
        // rev/s: 3000 rpm = 50 rev/s; 10 + 2 * 50 = 110 W.
        let yaml_rps =
            "type: accessory\ndrive_ratio: 2\npower_polynomial:\n  speed_unit: rev/s\n  coefficients: [10, 2]\n";
        let mut rps = TestBuild::new(yaml_rps).build();
        let v3 = at(&mut rps, rpm(1500.0));
        assert!(rel(v3.get(OUT.friction_power), 110.0) < 1e-12);
    }

    #[test]
    fn negative_polynomial_power_is_clamped_with_a_warning() {
        // 100 - 0.05 n is negative above 2000 rpm: 100 - 0.05 * 3000 = -50 -> 0 W.
        let yaml =
            "type: accessory\ndrive_ratio: 1\npower_polynomial:\n  speed_unit: rpm\n  coefficients: [100, -0.05]\n";
        let mut fan = TestBuild::new(yaml).build();
        let v = at(&mut fan, rpm(3000.0));
        check_energy(&v, &P, rpm(3000.0));
        assert_eq!(v.get(OUT.friction_power), 0.0);
        let w = fan.take_warnings();
        assert_eq!(w.len(), 1);
        assert!(w[0].message.contains("-50 W"), "{}", w[0].message);
        let v = at(&mut fan, rpm(1000.0));
        assert!(rel(v.get(OUT.friction_power), 50.0) < 1e-12);
        assert!(fan.take_warnings().is_empty());
    }

    #[test]
    fn bad_specs_name_the_parameter() {
        let e =
            TestBuild::new(&TYPE.example.replace("[1500 rpm, 4000 rpm, 8000 rpm]", "[1500 rpm, 8000 rpm, 4000 rpm]"))
                .error();
        assert_eq!(e.param.as_deref(), Some("power_table.speeds"));
        assert!(e.message.contains("increase strictly"), "{}", e.message);
        let e = TestBuild::new(&TYPE.example.replace("[150 W, 300 W, 600 W]", "[150 W, 300 W]")).error();
        assert_eq!(e.param.as_deref(), Some("power_table.powers"));
        let e = TestBuild::new(&TYPE.example.replace("150 W", "-150 W")).error();
        assert_eq!(e.param.as_deref(), Some("power_table.powers"));
        let e = TestBuild::new(&TYPE.example.replace("[1500 rpm,", "[-1500 rpm,")).error();
        assert_eq!(e.param.as_deref(), Some("power_table.speeds"));
        let e = TestBuild::new(&TYPE.example.replace("drive_ratio: 2.8", "drive_ratio: -2.8")).error();
        assert_eq!(e.param.as_deref(), Some("drive_ratio"));
        let e = TestBuild::new(&TYPE.example.replace("drive_efficiency: 0.95", "drive_efficiency: 0")).error();
        assert_eq!(e.param.as_deref(), Some("drive_efficiency"));
        let e = TestBuild::new(&format!("{}power_polynomial:\n  speed_unit: rpm\n  coefficients: [1]\n", TYPE.example))
            .error();
        assert!(e.message.contains("both"), "{}", e.message);
        let e = TestBuild::new("type: accessory\ndrive_ratio: 1\n").error();
        assert!(e.valid.as_deref().unwrap_or("").contains("exactly one"), "{e:?}");
        let e = TestBuild::new(
            "type: accessory\ndrive_ratio: 1\npower_polynomial:\n  speed_unit: rpm\n  coefficients: []\n",
        )
        .error();
        assert_eq!(e.param.as_deref(), Some("power_polynomial.coefficients"));
        // The drive ratio is required: the table is in the accessory's own speed.
        let err = serde_yaml::from_str::<Box<dyn BlockSpec>>(
            "type: accessory\npower_polynomial:\n  speed_unit: rpm\n  coefficients: [1]\n",
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("drive_ratio"), "{err}");
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(
            "type: accessory\ndrive_ratio: 1\npower_polynomial:\n  speed_unit: furlongs\n  coefficients: [1]\n"
        )
        .is_err());
    }
}
