//! Shared helpers of the integration tests: seeded random states of the default model, two
//! loops run side by side, and a log sink for FMU instances.
#![allow(dead_code)]

use free_floating_servicer::dynamics::kinematics::forward_kinematics;
use free_floating_servicer::robot::{Data, Model, VectorJ, VectorV};
use free_floating_servicer::servicer::{Servicer, ServicerParameters};
use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

pub fn uniform<const N: usize>(rng: &mut ChaCha8Rng, half_width: f64) -> nalgebra::SVector<f64, N> {
    nalgebra::SVector::<f64, N>::from_fn(|_, _| rng.gen_range(-half_width..half_width))
}

pub fn random_rotation(rng: &mut ChaCha8Rng) -> UnitQuaternion<f64> {
    let axis = uniform::<3>(rng, 1.0);
    UnitQuaternion::from_scaled_axis(axis * 2.5)
}

/// A random configuration and velocity: q ∈ ±2 rad, c ∈ ±1 m, ν_b ∈ ±0.5, q̇ ∈ ±1.5 rad/s.
pub struct RandomState {
    pub base_position: Vector3<f64>,
    pub base_orientation: UnitQuaternion<f64>,
    pub q: VectorJ,
    pub nu: VectorV,
}

pub fn random_state(rng: &mut ChaCha8Rng) -> RandomState {
    let base_position = uniform::<3>(rng, 1.0);
    let base_orientation = random_rotation(rng);
    let q = uniform::<7>(rng, 2.0);
    let mut nu = VectorV::zeros();
    nu.fixed_rows_mut::<6>(0).copy_from(&uniform::<6>(rng, 0.5));
    nu.fixed_rows_mut::<7>(6).copy_from(&uniform::<7>(rng, 1.5));
    RandomState { base_position, base_orientation, q, nu }
}

pub fn kinematics_at(model: &Model, s: &RandomState) -> Data {
    let mut data: Data = Data::default();
    forward_kinematics(model, &mut data, &s.base_position, &s.base_orientation, &s.q);
    data
}

/// Largest absolute entry of a difference, relative to max(1, largest entry of the reference).
pub fn rel_err<R: nalgebra::Dim, C: nalgebra::Dim, S1, S2>(
    ours: &nalgebra::Matrix<f64, R, C, S1>,
    reference: &nalgebra::Matrix<f64, R, C, S2>,
) -> f64
where
    S1: nalgebra::RawStorage<f64, R, C>,
    S2: nalgebra::RawStorage<f64, R, C>,
{
    let scale = reference.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    ours.iter().zip(reference.iter()).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())) / scale
}

/// A JSON array of numbers (reference data files) as a vector.
pub fn json_vector(v: &serde_json::Value) -> nalgebra::DVector<f64> {
    let a = v.as_array().unwrap();
    nalgebra::DVector::from_iterator(a.len(), a.iter().map(|x| x.as_f64().unwrap()))
}

/// A JSON array of N numbers as a fixed-size vector.
pub fn json_fixed<const N: usize>(v: &serde_json::Value) -> nalgebra::SVector<f64, N> {
    nalgebra::SVector::from_column_slice(json_vector(v).as_slice())
}

/// A JSON list of R rows of C numbers as a matrix.
pub fn json_matrix<const R: usize, const C: usize>(v: &serde_json::Value) -> nalgebra::SMatrix<f64, R, C> {
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), R);
    nalgebra::SMatrix::from_fn(|r, c| rows[r][c].as_f64().unwrap())
}

/// A log sink that keeps every message as "[category] text" (for the FMU-instance tests).
#[derive(Clone, Default)]
pub struct Collect(pub std::sync::Arc<std::sync::Mutex<Vec<String>>>);

impl free_floating_servicer::fmu::log::LogSink for Collect {
    fn emit(
        &self,
        _: free_floating_servicer::fmu::log::LogLevel,
        c: free_floating_servicer::fmu::log::LogCategory,
        m: &str,
    ) {
        self.0.lock().unwrap().push(format!("[{}] {m}", c.name()));
    }
}

impl Collect {
    /// The last message, or "".
    pub fn last(&self) -> String {
        self.0.lock().unwrap().last().cloned().unwrap_or_default()
    }
}

/// Runs a loop with `a` and one with `b` on the default model side by side, `steps` steps of
/// `dt` each, and returns the largest difference of any output after any step.
pub fn largest_output_difference(a: ServicerParameters, b: ServicerParameters, steps: usize, dt: f64) -> f64 {
    let mut a = Servicer::new(Model::built_arm(), a).unwrap();
    let mut b = Servicer::new(Model::built_arm(), b).unwrap();
    let mut worst = 0.0f64;
    for _ in 0..steps {
        a.advance(dt).unwrap();
        b.advance(dt).unwrap();
        let (oa, ob) = (a.outputs().unwrap().values(), b.outputs().unwrap().values());
        worst = oa.iter().zip(&ob).fold(worst, |m, (x, y)| m.max((x - y).abs()));
    }
    worst
}
