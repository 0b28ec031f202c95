//! Block `cylinder`: the gas pressure in one cylinder of a four-stroke engine, from a motored
//! compression model or a measured pressure trace ([`crate::physics::cylinder_pressure`]).
//!
//! The volume follows the con-rod's `piston_position` input: `V = V_c + A s`,
//! `V_c = V_d / (CR - 1)`. The motored model also needs the volumes at intake valve closing
//! and exhaust valve opening, which lie at throw angles where the block has no input; it takes
//! them from its own slider crank (crank radius `stroke / 2`, `rod_length`, `pin_offset`),
//! which must match the con-rod's geometry. The block checks this at every step and warns once when the
//! `piston_position` it receives differs from its own geometry.
//!
//! `model`: `motored` uses the polytropic model always; `trace` the trace always (scaled by the
//! operating point's load above the motored curve); `auto` (default) the trace when the
//! operating point is fired and a trace is given, or the Wiebe heat release of `combustion`
//! when fired without a trace, else the motored model; `wiebe` the heat release always (at the
//! operating point's load); `open` is the
//! cylinder without its head of a strip test (001 ch 6.5.2), at `intake_pressure` throughout.

use std::f64::consts::PI;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_positive, Block, BlockError, BlockSpec, BlockWarning, BuildContext, BuildError, EngineMode, Inputs,
    Interface, Outputs, Quantity, StepContext,
};
use crate::physics::cylinder_pressure::{
    bore_area, clearance_volume, fired_pressure, FiredCycle, MotoredCycle, WiebeCombustion, TYPICAL_MOTORED_EXPONENT,
};
use crate::physics::kinematics::SliderCrank;
use crate::physics::table::{parse_xy_csv, PeriodicTable};
use crate::units::{unit_list, Angle, Dimension, Energy, Length, Pressure, Ratio};

/// Which pressure the cylinder outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PressureModel {
    /// The trace when the operating point is fired and a trace is given, else motored.
    #[default]
    Auto,
    /// The polytropic motored model.
    Motored,
    /// The pressure trace, scaled by load above the motored curve.
    Trace,
    /// No cylinder head (a strip test's open cylinders, 001 ch 6.5.2): the gas above the
    /// piston stays at `intake_pressure`, no compression.
    Open,
    /// The Wiebe combustion model (`combustion`), scaled by load, in every mode.
    Wiebe,
}

fn default_wiebe_a() -> Ratio {
    Ratio(5.0)
}
fn default_wiebe_m() -> Ratio {
    Ratio(2.0)
}

/// A Wiebe heat release for fired operating points (Heywood 1988, eq 9.23).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CombustionSpec {
    /// Heat released per cycle at full load (load 1): fuel mass per cycle times its lower
    /// heating value times the combustion efficiency. Scaled by the operating point's load.
    pub heat_release: Energy,
    /// Start of combustion, crank angle from firing TDC (negative before TDC).
    pub start: Angle,
    /// Combustion duration (0-100 % burned), in (0, 180] deg.
    pub duration: Angle,
    /// Wiebe efficiency parameter a; default 5 (Heywood: 99.3 % burned at the end).
    #[serde(default = "default_wiebe_a")]
    pub a: Ratio,
    /// Wiebe form factor m; default 2 (Heywood).
    #[serde(default = "default_wiebe_m")]
    pub m: Ratio,
}

fn default_intake_pressure() -> Pressure {
    Pressure(1.0e5)
}
fn default_exhaust_pressure() -> Pressure {
    Pressure(1.05e5)
}
fn default_exponent() -> Ratio {
    Ratio(TYPICAL_MOTORED_EXPONENT)
}
fn default_ivc() -> Angle {
    Angle(30f64.to_radians())
}
fn default_evo() -> Angle {
    Angle(40f64.to_radians())
}
fn default_overlap() -> Angle {
    Angle(40f64.to_radians())
}
fn default_trace_unit() -> String {
    "bar".to_string()
}

/// One cylinder of a four-stroke engine: geometry, motored model and an optional pressure trace.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CylinderSpec {
    /// Cylinder bore.
    pub bore: Length,
    /// Stroke: twice the con-rod's crank radius (the nominal stroke of data sheets). The
    /// displaced volume is the bore area times the piston's travel, which a pin offset makes
    /// slightly longer than the stroke.
    pub stroke: Length,
    /// Compression ratio `(V_d + V_c) / V_c`, more than 1.
    pub compression_ratio: Ratio,
    /// Con-rod length, as in the con-rod block: places the valve events in volume.
    pub rod_length: Length,
    /// Piston-pin offset, as in the con-rod block; default 0.
    #[serde(default)]
    pub pin_offset: Length,
    /// `auto` (default), `motored`, `trace`, `wiebe` (the `combustion` heat release), or `open`
    /// (no head: `intake_pressure` throughout).
    #[serde(default)]
    pub model: PressureModel,
    /// Motored model: absolute intake pressure, also the pressure at intake valve closing;
    /// default 1 bar.
    #[serde(default = "default_intake_pressure")]
    pub intake_pressure: Pressure,
    /// Motored model: absolute exhaust pressure during the exhaust stroke; default 1.05 bar.
    #[serde(default = "default_exhaust_pressure")]
    pub exhaust_pressure: Pressure,
    /// Motored model: polytropic exponent of compression and expansion, in [1, 1.67]; default
    /// 1.33 (Heywood 1988, ch. 9: 1.3 +- 0.05; air alone sits on the upper side).
    #[serde(default = "default_exponent")]
    pub polytropic_exponent: Ratio,
    /// Intake valve closing, crank angle after BDC, in [0, 90] deg; default 30 deg.
    #[serde(default = "default_ivc")]
    pub intake_valve_closing: Angle,
    /// Exhaust valve opening, crank angle before BDC, in (0, 90] deg; default 40 deg.
    #[serde(default = "default_evo")]
    pub exhaust_valve_opening: Angle,
    /// Motored model: width of the exhaust-to-intake pressure blend centred on gas-exchange
    /// TDC, in (0, 180] deg; default 40 deg.
    #[serde(default = "default_overlap")]
    pub valve_overlap: Angle,
    /// Pressure trace: path of a CSV file (relative to the model file) of crank angle in deg
    /// from firing TDC and absolute pressure, one period of 720 deg (e.g. -360 to 360 or 0 to
    /// 719), sorted by angle; header line and `#` comments allowed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trace: Option<String>,
    /// Unit of the trace's pressure column (`bar`, `MPa`, `kPa`, `Pa`); default bar.
    #[serde(default = "default_trace_unit")]
    pub trace_pressure_unit: String,
    /// A Wiebe heat release for fired points without a trace (model `auto` uses it when the
    /// operating point is fired and no trace is given; model `wiebe` always).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub combustion: Option<CombustionSpec>,
}

impl CylinderSpec {
    fn read_trace(&self, ctx: &BuildContext<'_>, path: &str) -> Result<PeriodicTable, BuildError> {
        let unit = self.trace_pressure_unit.trim();
        let &(_, scale, offset) =
            Dimension::Pressure.units().iter().find(|u| u.0 == unit && !u.0.is_empty()).ok_or_else(|| {
                BuildError::param("trace_pressure_unit", format!("`{unit}` is not a pressure unit"))
                    .valid(unit_list(Dimension::Pressure))
            })?;
        let text =
            (ctx.read_data)(path).map_err(|e| BuildError::param("trace", format!("cannot read `{path}`: {e}")))?;
        let (angles, pressures) =
            parse_xy_csv(&text).map_err(|e| BuildError::param("trace", format!("`{path}`: {e}")))?;
        let xs: Vec<f64> = angles.iter().map(|a| a.to_radians()).collect();
        let ys: Vec<f64> = pressures.iter().map(|p| p * scale + offset).collect();
        if let Some(i) = ys.iter().position(|&p| p.is_nan() || p <= 0.0) {
            return Err(BuildError::param(
                "trace",
                format!("`{path}`: sample {} at {} deg has pressure {} Pa", i + 1, angles[i], ys[i]),
            )
            .valid("absolute pressures (> 0); check trace_pressure_unit"));
        }
        let table = PeriodicTable::new(xs, ys, 4.0 * PI)
            .map_err(|e| BuildError::param("trace", format!("`{path}` (angles in deg): {e}")))?;
        let (gap, at_wrap) = table.largest_gap();
        if at_wrap {
            let covered = (table.xs()[table.xs().len() - 1] - table.xs()[0]).to_degrees();
            return Err(BuildError::param(
                "trace",
                format!("`{path}` covers {covered:.1} deg of the 720 deg cycle: a gap of {:.1} deg", gap.to_degrees()),
            )
            .valid("a trace over the whole cycle (e.g. -360 to 360 deg)"));
        }
        Ok(table)
    }

    fn validate(&self, ctx: &BuildContext<'_>) -> Result<Cylinder, BuildError> {
        if ctx.strokes != 4 {
            return Err(BuildError::block(format!(
                "the cylinder block models four-stroke cylinders; this engine has {} strokes",
                ctx.strokes
            )));
        }
        let bore = require_positive("bore", self.bore.si())?;
        let stroke = require_positive("stroke", self.stroke.si())?;
        let cr = self.compression_ratio.si();
        if !(cr.is_finite() && cr > 1.0) {
            return Err(BuildError::param("compression_ratio", format!("must exceed 1, got {cr}"))
                .valid("a ratio > 1 (diesels 14-22, spark ignition 9-13)"));
        }
        let rod_length = require_positive("rod_length", self.rod_length.si())?;
        let crank = SliderCrank::new(0.5 * stroke, rod_length, self.pin_offset.si()).map_err(|e| {
            BuildError::param("rod_length", e)
                .valid("the con-rod length of this cylinder, longer than stroke / 2 + |pin_offset|")
        })?;
        let area = bore_area(bore);
        let v_c = clearance_volume(area * crank.stroke(), cr);
        let ivc = self.intake_valve_closing.si();
        let evo = self.exhaust_valve_opening.si();
        let volume_at = |th: f64| v_c + area * crank.piston_position(th);
        let motored = MotoredCycle::new(
            self.intake_pressure.si(),
            self.exhaust_pressure.si(),
            self.polytropic_exponent.si(),
            ivc,
            evo,
            self.valve_overlap.si(),
            volume_at(-PI + ivc),
            volume_at(PI - evo),
        )
        .map_err(|(param, message)| BuildError::param(param, message))?;
        let trace = match &self.trace {
            Some(path) => Some(self.read_trace(ctx, path)?),
            None => None,
        };
        if self.model == PressureModel::Wiebe && self.combustion.is_none() {
            return Err(BuildError::param("combustion", "model `wiebe` needs a `combustion` heat release")
                .valid("combustion: { heat_release: 12 kJ, start: -5 deg, duration: 60 deg }"));
        }
        let fired = match &self.combustion {
            None => None,
            Some(c) => {
                let q = c.heat_release.si();
                if !(q >= 0.0 && q.is_finite()) {
                    return Err(BuildError::param("combustion.heat_release", format!("must be >= 0, got {q} J"))
                        .valid("the heat released per cycle at full load, e.g. `12 kJ`"));
                }
                let duration = c.duration.si();
                if !(duration > 0.0 && duration <= PI) {
                    return Err(BuildError::param(
                        "combustion.duration",
                        format!("must lie in (0, 180] deg, got {} deg", duration.to_degrees()),
                    )
                    .valid("a burn duration such as `60 deg`"));
                }
                let start = c.start.si();
                if !(start > motored.ivc_angle() && start + duration < motored.evo_angle() + PI) {
                    return Err(BuildError::param(
                        "combustion.start",
                        format!("{} deg is outside the closed cycle", start.to_degrees()),
                    )
                    .valid(format!(
                        "a start after intake valve closing ({:.0} deg) and before exhaust valve opening",
                        motored.ivc_angle().to_degrees()
                    )));
                }
                let (a, m) = (c.a.si(), c.m.si());
                if !(a > 0.0 && a.is_finite() && m >= 0.0 && m.is_finite()) {
                    return Err(BuildError::param("combustion.a", format!("a = {a} and m = {m}"))
                        .valid("a > 0 (5 typical) and m >= 0 (2 typical)"));
                }
                let load = ctx.operating_point.load;
                let combustion = WiebeCombustion { heat_release: q * load.max(0.0), start, duration, a, m };
                Some(FiredCycle::new(&motored, &combustion, &volume_at, 0.1f64.to_radians()))
            }
        };
        if self.model == PressureModel::Trace && trace.is_none() {
            return Err(BuildError::param("trace", "model `trace` needs a pressure trace")
                .valid("the path of a CSV of crank angle (deg) and pressure, or model `auto` / `motored`"));
        }
        let interface = Interface::new(&PORTS).single_section();
        let ports = CylinderPorts {
            throw_angle: interface.input(IN.throw_angle),
            piston_position: interface.input(IN.piston_position),
            pressure: interface.output(OUT.pressure),
            volume: interface.output(OUT.volume),
        };
        Ok(Cylinder {
            area,
            clearance_volume: v_c,
            stroke,
            crank,
            motored,
            trace,
            fired,
            model: self.model,
            open_pressure: self.intake_pressure.si(),
            interface,
            ports,
            geometry_warned: false,
            warnings: Vec::new(),
        })
    }
}

#[typetag::serde(name = "cylinder")]
impl BlockSpec for CylinderSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        Ok(Box::new(self.validate(ctx)?))
    }
}

/// Port indices, looked up once at build.
#[derive(Clone, Copy, Debug)]
struct CylinderPorts {
    throw_angle: usize,
    piston_position: usize,
    pressure: usize,
    volume: usize,
}

/// The runtime cylinder.
#[derive(Debug)]
pub struct Cylinder {
    area: f64,
    clearance_volume: f64,
    stroke: f64,
    crank: SliderCrank,
    motored: MotoredCycle,
    trace: Option<PeriodicTable>,
    /// The Wiebe cycle at this operating point's load, if a combustion model is given.
    fired: Option<FiredCycle>,
    model: PressureModel,
    /// The pressure of model `open`.
    open_pressure: f64,
    interface: Interface,
    ports: CylinderPorts,
    geometry_warned: bool,
    warnings: Vec<BlockWarning>,
}

impl Cylinder {
    /// The motored model's parameters.
    pub fn motored(&self) -> &MotoredCycle {
        &self.motored
    }

    /// Clearance volume, m3.
    pub fn clearance_volume(&self) -> f64 {
        self.clearance_volume
    }

    /// Whether the trace is used at this operating point.
    fn uses_trace(&self, mode: EngineMode) -> bool {
        match self.model {
            PressureModel::Motored | PressureModel::Open | PressureModel::Wiebe => false,
            PressureModel::Trace => true,
            PressureModel::Auto => mode == EngineMode::Fired && self.trace.is_some(),
        }
    }
}

impl Block for Cylinder {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let th = inputs.get(self.ports.throw_angle);
        let s = inputs.get(self.ports.piston_position);
        let volume = self.clearance_volume + self.area * s;
        if !(th.is_finite() && volume.is_finite() && volume > 0.0) {
            return Err(BlockError::new(format!(
                "throw angle {th} rad and piston position {s} m give no valid cylinder volume ({volume} m3)"
            )));
        }
        if !self.geometry_warned {
            let own = self.crank.piston_position(th);
            if (s - own).abs() > 1e-6 * self.stroke + 1e-9 {
                self.geometry_warned = true;
                self.warnings.push(BlockWarning {
                    message: format!(
                        "piston_position {:.4} mm differs from this cylinder's stroke/rod_length/pin_offset ({:.4} mm) \
                         at throw angle {:.1} deg: the valve-event volumes of the motored model do not match the con-rod",
                        s * 1e3,
                        own * 1e3,
                        th.to_degrees()
                    ),
                });
            }
        }
        let motored = self.motored.pressure(th, volume);
        let mode = ctx.operating_point.mode;
        let use_wiebe = match self.model {
            PressureModel::Wiebe => true,
            PressureModel::Auto => mode == EngineMode::Fired && self.trace.is_none(),
            _ => false,
        };
        let pressure = match &self.trace {
            _ if self.model == PressureModel::Open => self.open_pressure,
            _ if use_wiebe && self.fired.is_some() => {
                self.fired.as_ref().expect("checked").pressure(&self.motored, th, volume)
            }
            Some(trace) if self.uses_trace(ctx.operating_point.mode) => {
                fired_pressure(motored, trace.eval(th), ctx.operating_point.load)
            }
            _ => motored,
        };
        outputs.set(self.ports.pressure, pressure);
        outputs.set(self.ports.volume, volume);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }
}

crate::ports! {
    inputs {
        throw_angle: input(Quantity::Angle, "crank angle from this cylinder's firing TDC, rad"),
        piston_position: input(Quantity::Length, "distance of the piston pin below its TDC position, m"),
    }
    outputs {
        pressure: output(Quantity::Pressure, "absolute gas pressure in the cylinder, Pa"),
        volume: output(Quantity::Volume, "cylinder volume V_c + A s, in m3"),
    }
}

fn schema(g: &mut SchemaGenerator) -> Schema {
    <CylinderSpec as JsonSchema>::json_schema(g)
}

/// Catalogue entry of `cylinder`.
pub const TYPE: BlockType = BlockType {
    tag: "cylinder",
    summary:
        "Four-stroke cylinder gas pressure: polytropic motored model, a pressure trace scaled by load, a Wiebe heat \
              release, or open (no head)",
    sources: "polytropic compression/expansion (Heywood 1988 ch. 9, n = 1.3 +- 0.05); Wiebe heat release (Heywood eq \
              9.23) in the single-zone first law; trace CSV vs crank angle (001, 002, 004)",
    fidelities: &[],
    default_group: None,
    ports: PORTS,
    example: "type: cylinder\nbore: 131.01 mm\nstroke: 158 mm\ncompression_ratio: 17\nrod_length: 267.5 mm\n",
    schema,
    roles: crate::block::Roles {
        teardown: crate::block::Teardown::Cylinder { open_parameter: "model", open_value: "open" },
        ..crate::block::Roles::PLAIN
    },
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::OperatingPoint;
    use crate::test_support::TestBuild;

    const TRACE: &str = "\
# synthetic fired trace, bar
angle,pressure
-360,1.0
-180,1.0
-90,3.0
-30,20.0
0,80.0
10,120.0
30,60.0
90,8.0
180,1.5
270,1.05
359,1.0
";

    fn op(mode: EngineMode, load: f64) -> OperatingPoint {
        OperatingPoint { speed: 125.0, oil_temperature: 363.15, mode, load }
    }

    fn build_with(yaml: &str, files: &[(&str, &str)], strokes: u32) -> Result<Box<dyn Block>, BuildError> {
        build_at(yaml, files, strokes, op(EngineMode::Motored, 1.0))
    }

    fn build_at(
        yaml: &str,
        files: &[(&str, &str)],
        strokes: u32,
        operating_point: OperatingPoint,
    ) -> Result<Box<dyn Block>, BuildError> {
        let build = TestBuild::new(yaml).name("cyl1/cylinder").strokes(strokes).operating_point(operating_point);
        files.iter().fold(build, |b, (path, text)| b.file(path, text)).try_build()
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        build_with(yaml, &[("fired.csv", TRACE)], 4)
    }

    fn error(yaml: &str) -> BuildError {
        match build(yaml) {
            Ok(_) => panic!("expected an error for {yaml}"),
            Err(e) => e,
        }
    }

    /// Pressure and volume at throw angle `th` with piston position `s`.
    fn step(block: &mut Box<dyn Block>, op: OperatingPoint, th: f64, s: f64) -> Result<(f64, f64), BlockError> {
        let ctx = StepContext {
            time: 0.0,
            crank_angle: th,
            cycle_angle: 4.0 * PI,
            step_angle: 0.01,
            step_time: 1e-4,
            cycle: 0,
            step: 0,
            operating_point: op,
        };
        let input = [th, s];
        let mut out = [0.0; 2];
        let offsets = [0, 1];
        let mut outputs = Outputs::new(&mut out, &offsets);
        block.compute(0, &ctx, &[], Inputs::new(&input, &offsets), &mut outputs)?;
        Ok((out[0], out[1]))
    }

    fn md13_crank() -> SliderCrank {
        SliderCrank::new(0.079, 0.2675, 0.0).unwrap()
    }

    #[test]
    fn wiebe_combustion_scales_with_load_and_is_motored_at_zero_load() {
        let yaml = format!("{}combustion: {{ heat_release: 10 kJ, start: -5 deg, duration: 60 deg }}\n", TYPE.example);
        let crank = md13_crank();
        let peak = |load: f64, mode: EngineMode| {
            let o = op(mode, load);
            let mut block = build_at(&yaml, &[], 4, o).unwrap();
            (0..=200)
                .map(|i| {
                    let th = (-20.0 + 0.5 * i as f64).to_radians();
                    step(&mut block, o, th, crank.piston_position(th)).unwrap().0
                })
                .fold(0.0, f64::max)
        };
        let motored = peak(1.0, EngineMode::Motored);
        let (half, full) = (peak(0.5, EngineMode::Fired), peak(1.0, EngineMode::Fired));
        assert!((peak(0.0, EngineMode::Fired) - motored).abs() < 1e-6 * motored);
        assert!(motored < half && half < full, "{motored} {half} {full}");
        // 10 kJ into a naturally aspirated 2.1 l cylinder (intake 1 bar): some 25 bar above the
        // 45 bar motored peak with a 60 deg burn starting before TDC.
        assert!(full > motored + 20e5 && full < motored + 60e5, "{full}");
        let err = build_at(&yaml.replace("60 deg", "0 deg"), &[], 4, op(EngineMode::Fired, 1.0)).err().unwrap();
        assert_eq!(err.param.as_deref(), Some("combustion.duration"));
        let err = build(&format!("{}model: wiebe\n", TYPE.example)).err().unwrap();
        assert_eq!(err.param.as_deref(), Some("combustion"));
    }

    #[test]
    fn open_cylinder_stays_at_intake_pressure() {
        let yaml = format!("{}model: open\nintake_pressure: 0.98 bar\n", TYPE.example);
        let mut block = build(&yaml).unwrap();
        let crank = md13_crank();
        for i in 0..=72 {
            let th = i as f64 * PI / 18.0;
            let (p, _) = step(&mut block, op(EngineMode::Fired, 1.0), th, crank.piston_position(th)).unwrap();
            assert_eq!(p, 0.98e5, "at {} deg", th.to_degrees());
        }
    }

    #[test]
    fn example_motored_cycle() {
        let mut block = build(TYPE.example).unwrap();
        assert_eq!(block.interface().sections.len(), 1);
        let crank = md13_crank();
        let area = PI / 4.0 * 0.13101f64.powi(2);
        let v_d = area * 0.158;
        let v_c = v_d / 16.0;
        let motored = op(EngineMode::Motored, 1.0);
        let (p_tdc, v_tdc) = step(&mut block, motored, 0.0, 0.0).unwrap();
        assert!((v_tdc - v_c).abs() < 1e-18);
        let (_, v_bdc) = step(&mut block, motored, PI, crank.piston_position(PI)).unwrap();
        assert!((v_bdc / v_tdc - 17.0).abs() < 1e-9);
        // Peak pressure = p_ivc (V_ivc / V_tdc)^n with IVC 30 deg after BDC.
        let v_ivc = v_c + area * crank.piston_position(-PI + 30f64.to_radians());
        let expected = 1e5 * (v_ivc / v_c).powf(1.33);
        assert!((p_tdc - expected).abs() < 1e-9 * expected, "{p_tdc} vs {expected}");
        // Symmetric about firing TDC over the closed part, continuous over the cycle.
        let mut last = None;
        for i in 0..=1440 {
            let th = i as f64 * PI / 360.0;
            let (p, _) = step(&mut block, motored, th, crank.piston_position(th)).unwrap();
            if let Some(prev) = last {
                let prev: f64 = prev;
                assert!((p - prev).abs() < 2.5e5, "jump at {} deg", th.to_degrees());
            }
            last = Some(p);
            if th < 130f64.to_radians() {
                let mirror = 4.0 * PI - th;
                let (q, _) = step(&mut block, motored, mirror, crank.piston_position(mirror)).unwrap();
                assert!((p - q).abs() <= 1e-9 * p);
            }
        }
        assert!(block.take_warnings().is_empty());
    }

    #[test]
    fn auto_model_uses_the_trace_when_fired_scaled_by_load() {
        let yaml = format!("{}trace: fired.csv\n", TYPE.example);
        let mut block = build(&yaml).unwrap();
        let crank = md13_crank();
        let th = 10f64.to_radians();
        let s = crank.piston_position(th);
        let (p_mot, _) = step(&mut block, op(EngineMode::Motored, 1.0), th, s).unwrap();
        let (p_full, _) = step(&mut block, op(EngineMode::Fired, 1.0), th, s).unwrap();
        let (p_half, _) = step(&mut block, op(EngineMode::Fired, 0.5), th, s).unwrap();
        assert!((p_full - 120e5).abs() < 1e-6);
        assert!((p_half - (p_mot + 0.5 * (120e5 - p_mot))).abs() < 1e-6);
        // Interpolation and wrap: 720 - 345 deg = 15 deg: between 10 (120 bar) and 30 (60 bar).
        let th = (720.0f64 + 15.0).to_radians();
        let (p, _) = step(&mut block, op(EngineMode::Fired, 1.0), th, crank.piston_position(th)).unwrap();
        assert!((p - 105e5).abs() < 1e-3, "{p}");
        // Across the trace's wrap, between 359 deg (1.0 bar) and 360 = -360 deg (1.0 bar).
        let th = 359.5f64.to_radians();
        let (p, _) = step(&mut block, op(EngineMode::Fired, 1.0), th, crank.piston_position(th)).unwrap();
        assert!((p - 1e5).abs() < 1e-6);
        // `motored` ignores the trace; `trace` uses it even when motored.
        let mut block = build(&format!("{yaml}model: motored\n")).unwrap();
        let th = 10f64.to_radians();
        let (p, _) = step(&mut block, op(EngineMode::Fired, 1.0), th, s).unwrap();
        assert_eq!(p, p_mot);
        let mut block = build(&format!("{yaml}model: trace\n")).unwrap();
        let (p, _) = step(&mut block, op(EngineMode::Motored, 1.0), th, s).unwrap();
        assert!((p - 120e5).abs() < 1e-6);
    }

    #[test]
    fn trace_units_and_errors() {
        let mpa = TRACE.replace("80.0", "8.0");
        let yaml = format!("{}trace: t.csv\ntrace_pressure_unit: MPa\n", TYPE.example);
        let mut block = build_with(&yaml, &[("t.csv", &mpa)], 4).unwrap();
        let (p, _) = step(&mut block, op(EngineMode::Fired, 1.0), 0.0, 0.0).unwrap();
        assert!((p - 8e6).abs() < 1e-6);
        let e = |files: &[(&str, &str)], yaml: &str| match build_with(yaml, files, 4) {
            Ok(_) => panic!("expected an error"),
            Err(e) => e,
        };
        let with_trace = format!("{}trace: t.csv\n", TYPE.example);
        let err = e(&[], &with_trace);
        assert_eq!(err.param.as_deref(), Some("trace"));
        assert!(err.message.contains("cannot read"));
        let err = e(&[("t.csv", "angle,p\n0,1\n10,x\n")], &with_trace);
        assert!(err.message.contains("line 3"), "{}", err.message);
        let err = e(&[("t.csv", "0,1\n10,2\n5,3\n")], &with_trace);
        assert!(err.message.contains("strictly"), "{}", err.message);
        let err = e(&[("t.csv", "-360,1\n0,50\n400,1\n")], &with_trace);
        assert!(err.message.contains("period"), "{}", err.message);
        let err = e(&[("t.csv", "-180,1\n0,50\n180,1\n")], &with_trace);
        assert!(err.message.contains("covers 360.0 deg"), "{}", err.message);
        let err = e(&[("t.csv", "-360,1\n0,-3\n359,1\n")], &with_trace);
        assert!(err.valid.unwrap().contains("absolute"));
        let err = e(&[("t.csv", TRACE)], &format!("{with_trace}trace_pressure_unit: psi\n"));
        assert_eq!(err.param.as_deref(), Some("trace_pressure_unit"));
        assert!(err.valid.unwrap().contains("MPa"));
        let err = e(&[], &format!("{}model: trace\n", TYPE.example));
        assert_eq!(err.param.as_deref(), Some("trace"));
    }

    #[test]
    fn rejects_bad_parameters() {
        let ex = TYPE.example;
        let param = |yaml: String| error(&yaml).param;
        assert_eq!(
            param(ex.replace("compression_ratio: 17", "compression_ratio: 1")).as_deref(),
            Some("compression_ratio")
        );
        assert_eq!(param(ex.replace("131.01 mm", "-1 mm")).as_deref(), Some("bore"));
        assert_eq!(param(ex.replace("158 mm", "0 mm")).as_deref(), Some("stroke"));
        assert_eq!(param(ex.replace("267.5 mm", "60 mm")).as_deref(), Some("rod_length"));
        assert_eq!(param(format!("{ex}polytropic_exponent: 2\n")).as_deref(), Some("polytropic_exponent"));
        assert_eq!(param(format!("{ex}intake_valve_closing: 120 deg\n")).as_deref(), Some("intake_valve_closing"));
        assert_eq!(param(format!("{ex}exhaust_valve_opening: 0 deg\n")).as_deref(), Some("exhaust_valve_opening"));
        assert_eq!(param(format!("{ex}valve_overlap: 0 deg\n")).as_deref(), Some("valve_overlap"));
        assert_eq!(param(format!("{ex}intake_pressure: 0 bar\n")).as_deref(), Some("intake_pressure"));
        assert!(error(&format!("{ex}model: fired\n")).message.contains("fired"));
        assert!(error(&format!("{ex}swirl: 1\n")).message.contains("swirl"));
        assert!(error(&ex.replace("131.01 mm", "131.01 kg")).message.contains("mass"));
        match build_with(ex, &[], 2) {
            Ok(_) => panic!("two strokes accepted"),
            Err(e) => assert!(e.message.contains("four-stroke")),
        }
    }

    #[test]
    fn warns_once_when_the_con_rod_geometry_differs() {
        // The same crank with a pin offset: consistent, no warning.
        let mut block = build(&format!("{}pin_offset: 1.5 mm\n", TYPE.example)).unwrap();
        let offset = SliderCrank::new(0.079, 0.2675, 0.0015).unwrap();
        for i in 0..72 {
            let th = i as f64 * 10f64.to_radians();
            step(&mut block, op(EngineMode::Motored, 1.0), th, offset.piston_position(th)).unwrap();
        }
        assert!(block.take_warnings().is_empty());
        // A different rod length: one warning.
        let mut block = build(TYPE.example).unwrap();
        let other = SliderCrank::new(0.079, 0.25, 0.0).unwrap();
        for i in 0..10 {
            let th = 0.3 + i as f64 * 0.1;
            step(&mut block, op(EngineMode::Motored, 1.0), th, other.piston_position(th)).unwrap();
        }
        let w = block.take_warnings();
        assert_eq!(w.len(), 1);
        assert!(w[0].message.contains("rod_length"));
        assert!(block.take_warnings().is_empty());
        // A volume that is not positive is an error, not a panic.
        assert!(step(&mut block, op(EngineMode::Motored, 1.0), 0.0, -1.0).is_err());
        assert!(step(&mut block, op(EngineMode::Motored, 1.0), f64::NAN, 0.0).is_err());
    }
}
