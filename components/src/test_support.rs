//! Test support: build a block from its YAML spec and step it through time the way the simulator
//! does (`src/sim/mod.rs`), so block tests exercise the same call sequence as a model run.
//!
//! One step of [`BlockStepper::step`]: every section's `compute` at the step start, the state
//! derivatives there, then (Heun) a predictor to the step end, the derivatives at the predicted
//! state and the trapezoidal corrector, and finally `end_step` with the step-start context, as
//! in the simulator. Inputs are given in the block's input order, vectors as two numbers.

use std::sync::Arc;

use crate::block::{
    Block, BlockSpec, BuildContext, BuildError, EngineMode, Inputs, OperatingPoint, OutputPort, Outputs, StepContext,
};
use crate::physics::oil::{grade, Oil};

/// An operating point at `speed` (rad/s), 90 degC oil, motored.
pub(crate) fn operating_point(speed: f64) -> OperatingPoint {
    OperatingPoint { speed, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 }
}

/// How a block under test is built: the one harness of every block's tests. The defaults are a
/// four-stroke engine at 125 rad/s, 90 degC oil, motored, no oil and no data files; set what a
/// test needs and call [`TestBuild::build`] (or [`TestBuild::error`] for a spec that must fail).
///
/// ```ignore
/// let block = TestBuild::new(YAML).oil_grade("SAE 15W-40").speed(300.0).build();
/// let err = TestBuild::new(BAD).error();
/// assert_eq!(err.param.as_deref(), Some("clearance"));
/// ```
#[derive(Clone)]
pub(crate) struct TestBuild {
    yaml: String,
    block_name: String,
    operating_point: OperatingPoint,
    strokes: u32,
    oils: Vec<(String, Arc<Oil>)>,
    files: Vec<(String, String)>,
}

impl TestBuild {
    /// A block from its YAML spec (`type:` first).
    pub fn new(yaml: &str) -> TestBuild {
        TestBuild {
            yaml: yaml.to_string(),
            block_name: "under_test".to_string(),
            operating_point: operating_point(125.0),
            strokes: 4,
            oils: Vec::new(),
            files: Vec::new(),
        }
    }
    /// The block's name in messages.
    pub fn name(mut self, name: &str) -> Self {
        self.block_name = name.to_string();
        self
    }
    /// Crank speed of the operating point, rad/s.
    pub fn speed(mut self, speed: f64) -> Self {
        self.operating_point.speed = speed;
        self
    }
    /// The whole operating point.
    pub fn operating_point(mut self, op: OperatingPoint) -> Self {
        self.operating_point = op;
        self
    }
    /// Strokes per cycle (2 or 4).
    pub fn strokes(mut self, strokes: u32) -> Self {
        self.strokes = strokes;
        self
    }
    /// The library oil `grade` as the oil block named `oil`.
    pub fn oil_grade(self, grade_name: &str) -> Self {
        let oil = grade(grade_name).expect("library oil");
        self.oil("oil", oil)
    }
    /// An oil block named `name`.
    pub fn oil(mut self, name: &str, oil: Oil) -> Self {
        self.oils.push((name.to_string(), Arc::new(oil)));
        self
    }
    /// A data file the spec may read (a pressure trace, a lift table).
    pub fn file(mut self, path: &str, text: &str) -> Self {
        self.files.push((path.to_string(), text.to_string()));
        self
    }
    /// Build, returning the spec's error (a YAML error as a block error).
    pub fn try_build(&self) -> Result<Box<dyn Block>, BuildError> {
        let spec: Box<dyn BlockSpec> =
            serde_yaml::from_str(&self.yaml).map_err(|e| BuildError::block(e.to_string()))?;
        let oils =
            |name: &str| -> Option<Arc<Oil>> { self.oils.iter().find(|(n, _)| n == name).map(|(_, o)| o.clone()) };
        let read = |path: &str| -> Result<String, String> {
            self.files
                .iter()
                .find(|(p, _)| p == path)
                .map(|(_, t)| t.clone())
                .ok_or_else(|| format!("no file `{path}`"))
        };
        let ctx = BuildContext {
            block_name: &self.block_name,
            operating_point: self.operating_point,
            strokes: self.strokes,
            oils: &oils,
            read_data: &read,
        };
        spec.build(&ctx)
    }
    /// Build; panics with the error if the spec does not build.
    pub fn build(&self) -> Box<dyn Block> {
        self.try_build().unwrap_or_else(|e| panic!("block builds: {e} ({:?})\n{}", e.param, self.yaml))
    }
    /// The build error; panics if the spec builds.
    pub fn error(&self) -> BuildError {
        match self.try_build() {
            Ok(_) => panic!("spec should not build:\n{}", self.yaml),
            Err(e) => e,
        }
    }
}

/// Build a block from its YAML with the library oil `oil_grade` available as the oil named `oil`.
pub(crate) fn build_block(yaml: &str, oil_grade: &str, speed: f64) -> Box<dyn Block> {
    TestBuild::new(yaml).oil_grade(oil_grade).speed(speed).build()
}

/// Offsets of consecutive ports of the given widths.
fn offsets(widths: impl Iterator<Item = usize>) -> Vec<usize> {
    widths
        .scan(0, |o, w| {
            let here = *o;
            *o += w;
            Some(here)
        })
        .collect()
}

/// A block stepped through time with the simulator's call sequence (Heun).
pub(crate) struct BlockStepper {
    pub block: Box<dyn Block>,
    /// The block's continuous states.
    pub x: Vec<f64>,
    input_offsets: Vec<usize>,
    output_offsets: Vec<usize>,
    outputs: Vec<f64>,
    n_inputs: usize,
    speed: f64,
    step_angle: f64,
    steps_per_cycle: usize,
    steps_taken: usize,
}

impl BlockStepper {
    /// `speed` is the crank speed (rad/s) the step times refer to, `step_angle` the crank-angle
    /// step (rad); a cycle is 720 deg.
    pub fn new(block: Box<dyn Block>, speed: f64, step_angle: f64) -> BlockStepper {
        let iface = block.interface().clone();
        let input_offsets = offsets(iface.inputs.iter().map(|p| p.quantity.width()));
        let n_inputs = iface.inputs.iter().map(|p| p.quantity.width()).sum();
        let output_offsets = offsets(iface.outputs.iter().map(|p| p.quantity.width()));
        let n_outputs = iface.outputs.iter().map(|p| p.quantity.width()).sum();
        let mut x = vec![0.0; iface.states.len()];
        block.initial_states(&mut x);
        let steps_per_cycle = (4.0 * std::f64::consts::PI / step_angle).round() as usize;
        BlockStepper {
            block,
            x,
            input_offsets,
            output_offsets,
            outputs: vec![f64::NAN; n_outputs],
            n_inputs,
            speed,
            step_angle,
            steps_per_cycle,
            steps_taken: 0,
        }
    }

    /// The context of step `k` since the start.
    fn context(&self, k: usize) -> StepContext {
        let cycle_angle = 4.0 * std::f64::consts::PI;
        let h = self.step_angle / self.speed;
        StepContext {
            time: k as f64 * h,
            crank_angle: ((k % self.steps_per_cycle) as f64 * self.step_angle) % cycle_angle,
            cycle_angle,
            step_angle: self.step_angle,
            step_time: h,
            cycle: k / self.steps_per_cycle,
            step: k % self.steps_per_cycle,
            operating_point: operating_point(self.speed),
        }
    }

    /// Take one step with `start` the inputs at the step start and `end` at the step end (the
    /// predictor's); returns the outputs computed at the step start.
    pub fn step(&mut self, start: &[f64], end: &[f64]) -> &[f64] {
        assert_eq!(start.len(), self.n_inputs, "inputs in port order, vectors as two numbers");
        assert_eq!(end.len(), self.n_inputs);
        let ctx = self.context(self.steps_taken);
        let sections = self.block.interface().sections.len();
        for s in 0..sections {
            let mut out = Outputs::new(&mut self.outputs, &self.output_offsets);
            self.block.compute(s, &ctx, &self.x, Inputs::new(start, &self.input_offsets), &mut out).expect("computes");
        }
        if !self.x.is_empty() {
            let n = self.x.len();
            let (mut dx1, mut dx2) = (vec![0.0; n], vec![0.0; n]);
            self.block.derivatives(&ctx, &self.x, Inputs::new(start, &self.input_offsets), &mut dx1).expect("rates");
            let h = ctx.step_time;
            let x_pred: Vec<f64> = self.x.iter().zip(&dx1).map(|(x, d)| x + h * d).collect();
            let ctx2 = StepContext {
                time: ctx.time + h,
                crank_angle: (ctx.crank_angle + ctx.step_angle) % ctx.cycle_angle,
                ..ctx
            };
            self.block.derivatives(&ctx2, &x_pred, Inputs::new(end, &self.input_offsets), &mut dx2).expect("rates");
            for i in 0..n {
                self.x[i] += 0.5 * h * (dx1[i] + dx2[i]);
            }
        }
        self.block.end_step(&ctx, &mut self.x, Inputs::new(start, &self.input_offsets)).expect("steps");
        self.steps_taken += 1;
        &self.outputs
    }

    /// Time of the next step's start, s.
    pub fn time(&self) -> f64 {
        self.context(self.steps_taken).time
    }

    /// Time step, s.
    pub fn step_time(&self) -> f64 {
        self.step_angle / self.speed
    }

    /// The output slot of port `port` (first component of a vector).
    pub fn output(&self, port: OutputPort) -> usize {
        self.output_offsets[self.block.interface().output(port)]
    }
}

/// The outputs of one evaluation of every section of a block (see [`evaluate`]), read by typed
/// port.
pub(crate) struct Evaluated {
    interface: crate::block::Interface,
    offsets: Vec<usize>,
    values: Vec<f64>,
}

#[allow(dead_code)] // Not every block test reads every form.
impl Evaluated {
    /// Every output value, in port order, vectors as two numbers.
    pub fn values(&self) -> &[f64] {
        &self.values
    }
    /// Scalar output `port` (the first member of an array port).
    pub fn get(&self, port: OutputPort) -> f64 {
        self.values[self.offsets[self.interface.output(port)]]
    }
    /// Vector output `port`.
    pub fn vector(&self, port: OutputPort) -> [f64; 2] {
        let o = self.offsets[self.interface.output(port)];
        [self.values[o], self.values[o + 1]]
    }
    /// Member `k` (from 1) of vector array output `port`.
    pub fn vector_member(&self, port: OutputPort, k: usize) -> [f64; 2] {
        let o = self.offsets[self.interface.output_member(port, k)];
        [self.values[o], self.values[o + 1]]
    }
    /// The block's friction-power output.
    pub fn friction_power(&self) -> f64 {
        let i = self.interface.friction_outputs();
        assert_eq!(i.len(), 1, "one friction-power output");
        self.values[self.offsets[i[0]]]
    }
    /// The outputs by port name, vectors as `name.x` and `name.y` (for tests that compare many
    /// outputs at once).
    pub fn by_name(&self) -> std::collections::HashMap<String, f64> {
        let mut named = std::collections::HashMap::new();
        for (p, &o) in self.interface.outputs.iter().zip(&self.offsets) {
            if p.quantity.width() == 2 {
                named.insert(format!("{}.x", p.name), self.values[o]);
                named.insert(format!("{}.y", p.name), self.values[o + 1]);
            } else {
                named.insert(p.name.clone(), self.values[o]);
            }
        }
        named
    }
}

/// A step context at `op`: time `time`, crank angle 0 of a 720 deg cycle, 0.5 deg steps of
/// `step_time` s, the first step of the first cycle.
pub(crate) fn step_context(op: OperatingPoint, time: f64, step_time: f64) -> StepContext {
    StepContext {
        time,
        crank_angle: 0.0,
        cycle_angle: 4.0 * std::f64::consts::PI,
        step_angle: 0.5f64.to_radians(),
        step_time,
        cycle: 0,
        step: 0,
        operating_point: op,
    }
}

/// Compute every section once at `ctx` with states `x` and `inputs` (in port order, vectors as
/// two numbers).
pub(crate) fn evaluate(
    block: &mut dyn Block,
    ctx: &StepContext,
    x: &[f64],
    inputs: &[f64],
) -> Result<Evaluated, crate::block::BlockError> {
    let interface = block.interface().clone();
    let input_offsets = offsets(interface.inputs.iter().map(|p| p.quantity.width()));
    let n_inputs: usize = interface.inputs.iter().map(|p| p.quantity.width()).sum();
    assert_eq!(n_inputs, inputs.len(), "inputs in port order, vectors as two numbers");
    let output_offsets = offsets(interface.outputs.iter().map(|p| p.quantity.width()));
    let mut values = vec![f64::NAN; interface.outputs.iter().map(|p| p.quantity.width()).sum()];
    for s in 0..interface.sections.len() {
        let mut outputs = Outputs::new(&mut values, &output_offsets);
        block.compute(s, ctx, x, Inputs::new(inputs, &input_offsets), &mut outputs)?;
    }
    Ok(Evaluated { interface, offsets: output_offsets, values })
}

/// [`evaluate`] a stateless block at `op` ([`step_context`] at time 0, 1e-4 s steps).
pub(crate) fn evaluate_at(
    block: &mut dyn Block,
    op: OperatingPoint,
    inputs: &[f64],
) -> Result<Evaluated, crate::block::BlockError> {
    evaluate(block, &step_context(op, 0.0, 1e-4), &[], inputs)
}

impl TestBuild {
    /// Build and wrap in a [`BlockStepper`] at the operating point's speed, stepping
    /// `step_angle` (rad) of crank angle.
    pub fn stepper(&self, step_angle: f64) -> BlockStepper {
        BlockStepper::new(self.build(), self.operating_point.speed, step_angle)
    }
}

/// SAE 15W-40 "A" of 003 app. A.2 (k = 0.1223 cSt, theta1 = 933.46, theta2 = 103.89,
/// mu_inf/mu_0 = 0.9) with 870 kg/m3 at 15 degC falling 6.4e-4 per K and 2e-8 1/Pa: the oil of
/// the ring-pack and skirt tests' hand values.
pub(crate) fn sae_15w40_a() -> Oil {
    use crate::physics::oil::{LinearDensity, Vogel};
    Oil {
        name: "15W-40".into(),
        vogel: Vogel { k: 0.1223e-6, theta1: 933.46, theta2: 103.89 },
        density: LinearDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 6.4e-4 },
        high_shear_ratio: 0.9,
        pressure_viscosity: 2.0e-8,
    }
}

/// Motored four-stroke cylinder pressure at crank angle `th` (0 = firing TDC) of the slider
/// crank `crank`: polytropic compression and expansion (n = 1.35, CR 18, 1 bar at BDC) with the
/// valves closed, 1 bar in the gas-exchange strokes; `scale` multiplies the part above 1 bar.
pub(crate) fn motored_pressure(crank: &crate::physics::kinematics::SliderCrank, th: f64, scale: f64) -> f64 {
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

/// A step context at crank speed `speed` (rad/s) past a run's first step (cycle 0, step 1, time
/// 0, crank angle 0, 0.5 deg steps of a 720 deg cycle): blocks that treat a run's first step
/// apart (the journal bearing's quasi-steady start) run as in any later step.
pub(crate) fn running_step_context(speed: f64) -> StepContext {
    StepContext { step: 1, ..step_context(operating_point(speed), 0.0, 0.5f64.to_radians() / speed) }
}

/// Where each input of `block` starts in a flat input buffer (vectors take two numbers).
pub(crate) fn input_offsets(block: &dyn Block) -> Vec<usize> {
    offsets(block.interface().inputs.iter().map(|p| p.quantity.width()))
}

/// The slot of output `port` (its first component) in the outputs [`compute_once`] returns.
pub(crate) fn output_slot(block: &dyn Block, port: OutputPort) -> usize {
    let iface = block.interface();
    iface.outputs[..iface.output(port)].iter().map(|p| p.quantity.width()).sum()
}

/// Run every section of `block` once at states `x` with `inputs` (in input order, vectors as two
/// numbers); returns the outputs in output order (NaN where no section wrote), vectors as two
/// numbers.
pub(crate) fn compute_once(block: &mut dyn Block, ctx: &StepContext, x: &[f64], inputs: &[f64]) -> Vec<f64> {
    evaluate(block, ctx, x, inputs).expect("computes").values
}
