//! The engine for validated parameters: which model and scheme each method resolves to (the
//! table in [`crate::steppers`]), set up at the release.

use crate::error::SpringsError;
use crate::models::{Classical, Combined, Delayed, OneMass, Relativistic, TwoMassModel};
use crate::params::{Method, Model, Params};
use crate::steppers::adaptive_retarded::{AdaptiveRetarded, Spring, TWO_MASS_TOLERANCE};
use crate::steppers::bisect_while::NeighbourCheck;
use crate::steppers::breaks::MAX_TRACKED_ORDER;
use crate::steppers::chain_verlet::ChainVerlet;
use crate::steppers::dopri::{Dopri, ADAPTIVE_TOLERANCE};
use crate::steppers::leapfrog::Leapfrog;
use crate::steppers::momentum_verlet::MomentumVerlet;
use crate::steppers::one_mass::OneMassEngine;
use crate::steppers::rk4::Rk4;
use crate::steppers::rk4_retarded::RetardedRk4;
use crate::steppers::thesis_verlet::ThesisVerlet;
use crate::steppers::Engine;

/// The engine of a run with these (already validated) parameters, at tau = 0.
pub fn build_engine(params: &Params) -> Result<Box<dyn Engine>, SpringsError> {
    let method = params.resolved_method()?;
    let (a, v, dt, tol) = (params.a, params.v1, params.dt, params.tol);
    let engine: Box<dyn Engine> = match params.model {
        Model::Classical => one_mass(Classical, method, (a, v), dt, tol, false),
        Model::Relativistic => {
            let model = Relativistic {
                stiffness: params.stiffness,
            };
            one_mass(model, method, (a, v), dt, tol, true)
        }
        Model::Delayed => two_mass(TwoMassModel::Delayed(Delayed), params, method),
        Model::Combined => {
            let combined = Combined {
                stiffness: params.stiffness,
            };
            two_mass(TwoMassModel::Combined(combined), params, method)
        }
        Model::Chain => {
            let chain = params.chain().ok_or_else(|| {
                SpringsError::invalid(
                    "beads",
                    "none",
                    "the chain model needs a rest length and a number of beads",
                )
            })?;
            let m1 = (params.a, params.v1);
            let m2 = (params.release_x2(), params.v2);
            Box::new(ChainVerlet::new(chain, m1, m2, params.dt))
        }
    };
    Ok(engine)
}

/// The engine of a delayed or combined run: one compiled engine per scheme for both models.
fn two_mass(model: TwoMassModel, params: &Params, method: Method) -> Box<dyn Engine> {
    let m1 = (params.a, params.v1);
    let m2 = (params.release_x2(), params.v2);
    let (dt, length, before) = (params.dt, params.length, params.pre_history());
    let check = NeighbourCheck::AsPrinted;
    match (params.model, method) {
        (Model::Delayed, Method::Thesis) => Box::new(ThesisVerlet::new(m1, m2, dt, check)),
        (_, Method::Thesis) => {
            let combined = Combined {
                stiffness: params.stiffness,
            };
            Box::new(MomentumVerlet::new(combined, m1, m2, dt, check))
        }
        (_, Method::Adaptive) => {
            let spring = Spring {
                length,
                before,
                max_order: MAX_TRACKED_ORDER,
            };
            let tol = params.tol.unwrap_or(TWO_MASS_TOLERANCE);
            Box::new(AdaptiveRetarded::with_spring(
                model, m1, m2, dt, tol, spring,
            ))
        }
        _ => Box::new(RetardedRk4::with_rest_length(
            model, m1, m2, dt, length, before,
        )),
    }
}

fn one_mass<M: OneMass + 'static>(
    model: M,
    method: Method,
    (a, v): (f64, f64),
    dt: f64,
    tol: Option<f64>,
    proper: bool,
) -> Box<dyn Engine> {
    match method {
        Method::Rk4 => Box::new(OneMassEngine::new(model, Rk4::default(), a, v, dt, proper)),
        Method::Adaptive => {
            let dopri = Dopri::with_tolerance(tol.unwrap_or(ADAPTIVE_TOLERANCE));
            Box::new(OneMassEngine::new(model, dopri, a, v, dt, proper))
        }
        _ => Box::new(OneMassEngine::new(model, Leapfrog, a, v, dt, proper)),
    }
}
