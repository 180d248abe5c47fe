//! The sampled-data clock of every model that runs on a grid (the closed loop, the base
//! emulator): the grid t_j = j·h and the time within a step, which grid point's sample is taken
//! or pending, which grid points are control instants, the bounded work of one call, the loop
//! of one call with its sampling rule and its rollback, and the checks of a restored clock.
//!
//! It owns time only: what a sample reads and what a step integrates stay with the system
//! (`SampledSystem`). It may use `crate::error` and nothing else of the crate (no FMU layer, no
//! model, no physics), so that any layer may use it. The bytes are the system's too: a state
//! format places the clock's numbers ([`ClockState`]) where its compatibility requires.
//!
//! **Sampling rule.** The sample at a grid point uses the inputs that hold there: those of the
//! call to `advance` whose interval `[t, t + step)` contains it. A grid point that is the end
//! of a step is therefore *not* sampled by that step: its sample waits for the inputs of the next
//! step (in FMI terms: the values set before `fmi2DoStep(t_c, h)` are the inputs at t_c).

use crate::error::{Error, Quantity, Result};

/// What a call to [`advance`] is given, as its errors name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Argument {
    /// The step to advance by (FMI's `communicationStepSize`).
    CommunicationStep,
}

impl Quantity for Argument {
    fn words(&self) -> &'static str {
        match self {
            Argument::CommunicationStep => "communication step size",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        &Argument::CommunicationStep
    }
}

/// At most this many grid steps in one call to `advance` (about 4 s of computation on this
/// project's machines): the bound on the work of one `fmi2DoStep`.
pub const MAX_STEPS_PER_CALL: u64 = 1_000_000;

/// Where a system stands on its grid (a plain value: cheap to copy for a rollback).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clock {
    /// The grid step h (s), > 0.
    h: f64,
    /// Every `substeps`-th grid point is a control instant (≥ 1).
    substeps: u64,
    /// What a grid step is called in messages, e.g. "integration step".
    unit: &'static str,
    grid_index: u64,
    /// Current time: ≥ the grid time by less than one step, within [`Clock::tol`] of it while a
    /// sample is pending.
    time: f64,
    /// Grid index of the last sample taken (`u64::MAX` before the first): the sample at
    /// `grid_index` is pending while this differs.
    sampled_index: u64,
}

/// The numbers of a [`Clock`] that a saved state holds (the rest follows from the parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClockState {
    pub grid_index: u64,
    pub time: f64,
    pub sampled_index: u64,
}

impl Clock {
    /// The clock at t = 0 with no sample taken, on a grid of step `h > 0` with a control instant
    /// every `substeps ≥ 1` grid points (the caller's parameters check both); `unit` names a grid
    /// step in messages.
    pub fn new(h: f64, substeps: u64, unit: &'static str) -> Self {
        Clock { h, substeps, unit, grid_index: 0, time: 0.0, sampled_index: u64::MAX }
    }

    /// The grid step h (s).
    pub fn h(&self) -> f64 {
        self.h
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn grid_index(&self) -> u64 {
        self.grid_index
    }
    /// The time of the current grid point.
    pub fn grid_time(&self) -> f64 {
        self.grid_index as f64 * self.h
    }
    /// Tolerance for "this time is that grid point".
    pub fn tol(&self) -> f64 {
        1e-6 * self.h
    }
    /// Time since the current grid point, 0 within [`Clock::tol`] of it.
    pub fn since_grid(&self) -> f64 {
        let tau = self.time - self.grid_time();
        if tau > self.tol() {
            tau
        } else {
            0.0
        }
    }
    /// The sample of the current grid point has not been taken.
    pub fn sample_pending(&self) -> bool {
        self.sampled_index != self.grid_index
    }
    /// The current grid point is a control instant.
    pub fn is_control_instant(&self) -> bool {
        self.grid_index.is_multiple_of(self.substeps)
    }

    /// Checks a communication step: finite, ≥ 0, and at most [`MAX_STEPS_PER_CALL`] grid steps
    /// (the message says how to split a longer one).
    pub fn check_step(&self, step: f64) -> Result<()> {
        if !(step.is_finite() && step >= 0.0) {
            return Err(bad_step(step));
        }
        let steps = ((self.time + step + self.tol()) / self.h).floor() - self.grid_index as f64;
        if steps > MAX_STEPS_PER_CALL as f64 {
            return Err(self.too_much_work(step, steps));
        }
        Ok(())
    }

    /// Out of line, so that the check of every call stays small enough to inline.
    #[cold]
    fn too_much_work(&self, step: f64, steps: f64) -> Error {
        let h = self.h;
        Error::TooMuchWork(format!(
            "a step of {step} s needs {steps:.3e} {}s of {h} s, more than the {MAX_STEPS_PER_CALL} one call may do; \
             split it into steps of at most {} s",
            self.unit,
            MAX_STEPS_PER_CALL as f64 * h
        ))
    }

    /// The numbers to save.
    pub fn saved(&self) -> ClockState {
        ClockState { grid_index: self.grid_index, time: self.time, sampled_index: self.sampled_index }
    }

    /// This clock at the saved numbers `s`, checked (the bytes may be forged): a finite time on
    /// the grid step of `s.grid_index`, and the sample there taken or, at the grid point itself,
    /// pending after the one before. On error, [`Error::Snapshot`] says which.
    pub fn restored(&self, s: ClockState) -> Result<Clock> {
        let ClockState { grid_index, time, sampled_index } = s;
        let (h, tol) = (self.h, self.tol());
        let t_grid = grid_index as f64 * h;
        if !(time.is_finite() && t_grid - tol <= time && time < t_grid + h - tol) {
            return Err(Error::Snapshot(format!(
                "time {time} s does not lie on {} {grid_index} of {h} s (expected [{}, {}) s)",
                self.unit,
                t_grid - tol,
                t_grid + h - tol
            )));
        }
        let previous = if grid_index == 0 { u64::MAX } else { grid_index - 1 };
        let pending_ok = sampled_index == previous && (time - t_grid).abs() <= tol;
        if !(sampled_index == grid_index || pending_ok) {
            return Err(Error::Snapshot(format!(
                "sample index {sampled_index} does not fit grid index {grid_index} at time {time} s"
            )));
        }
        Ok(Clock { grid_index, time, sampled_index, ..*self })
    }
}

#[cold]
fn bad_step(step: f64) -> Error {
    Error::invalid(Argument::CommunicationStep, step, "must be finite and >= 0")
}

/// What the clock drives: the system samples its inputs at grid points and integrates between
/// them. Its methods are called by [`advance`] only (they do not move the clock themselves).
pub(crate) trait SampledSystem {
    /// What restores the system after a failed call.
    type Checkpoint;
    /// The system's clock.
    fn clock(&mut self) -> &mut Clock;
    /// Checks what the call's samples will use, before anything changes.
    fn check_inputs(&self) -> Result<()>;
    /// What restores the system if the call fails (taken after the checks).
    fn checkpoint(&mut self) -> Self::Checkpoint;
    /// Restores the system from `checkpoint` (the clock is restored by [`advance`]).
    fn roll_back(&mut self, checkpoint: Self::Checkpoint);
    /// Takes the sample of grid point `index` (the current one) with the current inputs.
    fn sample(&mut self, index: u64, is_control_instant: bool) -> Result<()>;
    /// Integrates one grid step of `h` s from the current grid point with the held samples.
    fn step(&mut self, h: f64) -> Result<()>;
    /// Checks the system at the end of the call (e.g. that its outputs are finite); an error
    /// rolls the call back.
    fn end(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Advances `system` by `step ≥ 0` s: for each grid point up to t + step, its sample if pending,
/// then one grid step; then the sample of a grid point strictly inside the interval, with this
/// call's inputs (the sampling rule). On error nothing has changed: the system is rolled back.
/// Errors: the step's ([`Clock::check_step`]), then the system's.
pub(crate) fn advance<S: SampledSystem>(system: &mut S, step: f64) -> Result<()> {
    advance_then(system, step, |_| Ok(()))
}

/// [`advance`], then `then` on the advanced system, as one operation: an error of `then` rolls
/// the call back too. One checkpoint serves both (the system's state is copied once per call).
pub(crate) fn advance_then<S: SampledSystem, R>(
    system: &mut S,
    step: f64,
    then: impl FnOnce(&mut S) -> Result<R>,
) -> Result<R> {
    system.clock().check_step(step)?;
    system.check_inputs()?;
    let checkpoint = system.checkpoint();
    let clock = *system.clock();
    let result = run(system, step).and_then(|()| system.end()).and_then(|()| then(system));
    if result.is_err() {
        system.roll_back(checkpoint);
        *system.clock() = clock;
    }
    result
}

fn run<S: SampledSystem>(system: &mut S, step: f64) -> Result<()> {
    let Clock { h, time, .. } = *system.clock();
    let t_end = time + step;
    let tol = system.clock().tol();
    while (system.clock().grid_index + 1) as f64 * h <= t_end + tol {
        if system.clock().sample_pending() {
            take_sample(system)?;
        }
        system.step(h)?;
        system.clock().grid_index += 1;
    }
    // A grid point strictly inside this step's interval is sampled with this step's inputs; one
    // at its end waits for the next step's.
    if system.clock().sample_pending() && system.clock().grid_time() < t_end - tol {
        take_sample(system)?;
    }
    system.clock().time = t_end;
    Ok(())
}

fn take_sample<S: SampledSystem>(system: &mut S) -> Result<()> {
    let clock = system.clock();
    let (index, is_control_instant) = (clock.grid_index, clock.is_control_instant());
    system.sample(index, is_control_instant)?;
    system.clock().sampled_index = index;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Event {
        /// A sample of grid point `index` that read `input`.
        Sample { index: u64, control: bool, input: f64 },
        /// A grid step from grid point `from`.
        Step { from: u64 },
    }

    /// A system that integrates x' = held (the held sample of `input`) and records what the
    /// clock asks of it; it fails a step from grid point `fail_from`, or at the end of a call
    /// with `fail_end`.
    struct Recorder {
        clock: Clock,
        input: f64,
        held: f64,
        x: f64,
        events: Vec<Event>,
        fail_from: Option<u64>,
        fail_end: bool,
    }

    /// The recorder's one input.
    #[derive(Clone, Copy, Debug, PartialEq)]
    struct TheInput;

    impl Quantity for TheInput {
        fn words(&self) -> &'static str {
            "input"
        }
        fn to_static(&self) -> &'static dyn Quantity {
            &TheInput
        }
    }

    impl Recorder {
        fn new(h: f64, substeps: u64) -> Self {
            let clock = Clock::new(h, substeps, "grid step");
            Recorder { clock, input: 0.0, held: 0.0, x: 0.0, events: Vec::new(), fail_from: None, fail_end: false }
        }
        /// Advances with `input` set; the events of this call.
        fn call(&mut self, input: f64, step: f64) -> Result<Vec<Event>> {
            self.input = input;
            let before = self.events.len();
            advance(self, step)?;
            Ok(self.events.split_off(before))
        }
    }

    impl SampledSystem for Recorder {
        type Checkpoint = (f64, f64);
        fn clock(&mut self) -> &mut Clock {
            &mut self.clock
        }
        fn check_inputs(&self) -> Result<()> {
            if !self.input.is_finite() {
                return Err(Error::non_finite_input(TheInput, 1, self.input));
            }
            Ok(())
        }
        fn checkpoint(&mut self) -> (f64, f64) {
            (self.held, self.x)
        }
        fn roll_back(&mut self, (held, x): (f64, f64)) {
            (self.held, self.x) = (held, x);
        }
        fn sample(&mut self, index: u64, control: bool) -> Result<()> {
            assert_eq!(index, self.clock.grid_index(), "the sample of the current grid point");
            self.events.push(Event::Sample { index, control, input: self.input });
            self.held = self.input;
            Ok(())
        }
        fn step(&mut self, h: f64) -> Result<()> {
            let from = self.clock.grid_index();
            self.events.push(Event::Step { from });
            if self.fail_from == Some(from) {
                return Err(Error::Numerical { context: "recorder".into(), reason: "step failed".into() });
            }
            self.x += self.held * h;
            Ok(())
        }
        fn end(&mut self) -> Result<()> {
            if self.fail_end {
                return Err(Error::Numerical { context: "recorder".into(), reason: "end failed".into() });
            }
            Ok(())
        }
    }

    use Event::{Sample, Step};

    fn sample(index: u64, control: bool, input: f64) -> Event {
        Sample { index, control, input }
    }

    #[test]
    fn a_communication_point_on_a_grid_point_leaves_its_sample_to_the_next_call() {
        let mut s = Recorder::new(0.125, 2);
        assert_eq!(
            s.call(1.0, 0.25).unwrap(),
            [sample(0, true, 1.0), Step { from: 0 }, sample(1, false, 1.0), Step { from: 1 }]
        );
        assert_eq!((s.clock.grid_index(), s.clock.time(), s.clock.sample_pending()), (2, 0.25, true));
        assert_eq!(s.clock.since_grid(), 0.0);
        // The pending sample at t = 0.25 reads the inputs of the next call.
        assert_eq!(s.call(2.0, 0.125).unwrap(), [sample(2, true, 2.0), Step { from: 2 }]);
        assert_eq!(s.x, 0.125 + 0.125 + 0.25);
    }

    #[test]
    fn steps_of_a_tenth_reach_the_grid_points_despite_rounding() {
        let mut s = Recorder::new(0.1, 1);
        for k in 0..30 {
            let events = s.call(k as f64, 0.1).unwrap();
            assert_eq!(events, [sample(k, true, k as f64), Step { from: k }], "call {k}");
        }
        assert_eq!(s.clock.grid_index(), 30);
        assert!(s.clock.sample_pending());
        assert_eq!(s.clock.since_grid(), 0.0, "{} vs {}", s.clock.time(), s.clock.grid_time());
    }

    #[test]
    fn a_grid_point_inside_the_interval_is_sampled_with_this_calls_inputs() {
        let mut s = Recorder::new(0.125, 4);
        // [0, 0.0625): no grid step, but grid point 0 lies inside.
        assert_eq!(s.call(1.0, 0.0625).unwrap(), [sample(0, true, 1.0)]);
        assert!(!s.clock.sample_pending());
        assert_eq!(s.clock.since_grid(), 0.0625);
        // [0.0625, 0.1875): the step from grid point 0 with the held sample, then grid point 1
        // (t = 0.125) inside the interval.
        assert_eq!(s.call(2.0, 0.125).unwrap(), [Step { from: 0 }, sample(1, false, 2.0)]);
        assert_eq!(s.x, 0.125);
        // To grid point 2 exactly: its sample waits.
        assert_eq!(s.call(3.0, 0.0625).unwrap(), [Step { from: 1 }]);
        assert_eq!((s.clock.grid_index(), s.clock.sample_pending()), (2, true));
        assert_eq!(s.x, 0.125 + 0.25);
    }

    #[test]
    fn a_step_of_zero_does_nothing_and_takes_no_sample() {
        let mut s = Recorder::new(0.125, 1);
        assert_eq!(s.call(1.0, 0.0).unwrap(), []);
        assert_eq!(s.clock.saved(), ClockState { grid_index: 0, time: 0.0, sampled_index: u64::MAX });
        s.call(1.0, 0.0625).unwrap();
        let before = s.clock;
        assert_eq!(s.call(2.0, 0.0).unwrap(), []);
        assert_eq!(s.clock, before);
    }

    #[test]
    fn tiny_steps_sample_once_and_step_once_per_grid_point() {
        let h = 1e-3;
        let mut s = Recorder::new(h, 1);
        let mut events = Vec::new();
        for k in 0..1000 {
            events.extend(s.call(k as f64, h / 100.0).unwrap());
        }
        let steps: Vec<u64> =
            events.iter().filter_map(|e| if let Step { from } = e { Some(*from) } else { None }).collect();
        let samples: Vec<(u64, f64)> = events
            .iter()
            .filter_map(|e| if let Sample { index, input, .. } = e { Some((*index, *input)) } else { None })
            .collect();
        assert_eq!(steps, (0..10).collect::<Vec<_>>());
        // Grid point j is sampled by the first call after it (call 100·j), once.
        assert_eq!(samples, (0..10).map(|j| (j, (100 * j) as f64)).collect::<Vec<_>>());
        // A step within the tolerance of a grid point ends on it.
        let mut s = Recorder::new(h, 1);
        s.call(1.0, h * (1.0 - 1e-7)).unwrap();
        assert_eq!((s.clock.grid_index(), s.clock.sample_pending(), s.clock.since_grid()), (1, true, 0.0));
    }

    #[test]
    fn every_substeps_grid_point_is_a_control_instant() {
        let mut s = Recorder::new(0.25, 3);
        let events = s.call(0.0, 2.0).unwrap();
        let control: Vec<u64> = events
            .iter()
            .filter_map(|e| if let Sample { index, control: true, .. } = e { Some(*index) } else { None })
            .collect();
        assert_eq!(control, [0, 3, 6]);
        assert_eq!(events.iter().filter(|e| matches!(e, Sample { .. })).count(), 8);
    }

    #[test]
    fn the_work_of_a_call_is_bounded() {
        let c = Clock::new(0.5, 1, "grid step");
        let max = MAX_STEPS_PER_CALL as f64 * 0.5;
        assert_eq!(c.check_step(max), Ok(()));
        let e = c.check_step(max + 0.5).unwrap_err();
        assert!(matches!(e, Error::TooMuchWork(_)), "{e:?}");
        let m = e.to_string();
        assert!(m.contains("more than the 1000000 one call may do") && m.contains("grid steps of 0.5 s"), "{m}");
        assert!(m.contains(&format!("at most {max} s")), "{m}");
        for bad in [-1e-9, f64::NAN, f64::INFINITY] {
            assert!(matches!(c.check_step(bad), Err(Error::InvalidValue { .. })), "{bad}");
        }
        // Refused before anything changes.
        let mut s = Recorder::new(0.5, 1);
        assert!(s.call(1.0, max + 0.5).is_err());
        assert_eq!((s.clock, s.events.len()), (Clock::new(0.5, 1, "grid step"), 0));
    }

    #[test]
    fn a_failed_call_restores_the_clock_and_the_system() {
        let mut s = Recorder::new(0.125, 1);
        s.call(1.0, 0.3).unwrap();
        let (clock, x, held) = (s.clock, s.x, s.held);
        s.fail_from = Some(4);
        assert!(matches!(s.call(5.0, 1.0), Err(Error::Numerical { .. })));
        assert_eq!((s.clock, s.x, s.held), (clock, x, held));
        s.fail_from = None;
        s.fail_end = true;
        assert!(s.call(5.0, 1.0).is_err());
        assert_eq!((s.clock, s.x, s.held), (clock, x, held));
        // Inputs refused by the system: nothing ran.
        s.fail_end = false;
        let before = s.events.len();
        assert!(matches!(s.call(f64::NAN, 1.0), Err(Error::NonFiniteInput { .. })));
        assert_eq!((s.clock, s.events.len()), (clock, before));
        // And the call runs as if the failures had not happened.
        let mut fresh = Recorder::new(0.125, 1);
        fresh.call(1.0, 0.3).unwrap();
        assert_eq!(s.call(5.0, 1.0).unwrap(), fresh.call(5.0, 1.0).unwrap());
        assert_eq!((s.clock, s.x), (fresh.clock, fresh.x));
    }

    #[test]
    fn a_saved_clock_is_restored_as_it_was() {
        let mut s = Recorder::new(0.1, 2);
        for step in [0.0, 0.05, 0.05, 0.1, 0.03, 0.27] {
            s.call(1.0, step).unwrap();
            let fresh = Clock::new(0.1, 2, "grid step");
            assert_eq!(fresh.restored(s.clock.saved()), Ok(s.clock));
        }
    }

    #[test]
    fn a_forged_clock_is_rejected() {
        let c = Clock::new(0.1, 1, "grid step");
        let (h, tol) = (0.1, c.tol());
        let state = |grid_index, time, sampled_index| ClockState { grid_index, time, sampled_index };
        let accepted = [
            state(0, 0.0, u64::MAX),
            state(0, 0.05, 0),
            state(3, 3.0 * h, 2),
            state(3, 3.0 * h + 0.5 * tol, 2),
            state(3, 3.0 * h - 0.5 * tol, 3),
            state(3, 3.5 * h, 3),
        ];
        for s in accepted {
            assert_eq!(c.restored(s).map(|c| c.saved()), Ok(s), "{s:?}");
        }
        let rejected = [
            (state(3, 4.0 * h, 3), "does not lie on grid step 3 of 0.1 s"),
            (state(3, 2.5 * h, 3), "does not lie on grid step 3"),
            (state(3, 4.0 * h - 0.5 * tol, 3), "does not lie on grid step 3"),
            (state(3, f64::NAN, 3), "does not lie on"),
            (state(3, f64::INFINITY, 3), "does not lie on"),
            (state(3, 3.5 * h, 2), "sample index 2 does not fit grid index 3"),
            (state(3, 3.0 * h, 1), "sample index 1 does not fit grid index 3"),
            (state(3, 3.0 * h, 4), "sample index 4 does not fit"),
            (state(0, 0.0, 5), "sample index 5 does not fit grid index 0"),
            (state(1, h, u64::MAX), "does not fit grid index 1"),
            (state(0, 0.05, u64::MAX), "does not fit grid index 0"),
        ];
        for (s, reason) in rejected {
            match c.restored(s) {
                Err(Error::Snapshot(m)) => assert!(m.contains(reason), "{s:?}: {m}"),
                other => panic!("{s:?} accepted: {other:?}"),
            }
        }
    }
}
