//! Normal perturbation (§8.6) for patterns that are not bump-only: POV-Ray samples the
//! pattern at four points of a small tetrahedron around the hit (delta 0.02) and tilts
//! the normal by `-5 · amount · value` along each tetrahedron direction, in pattern
//! space (normal.cpp `Perturb_Normal`, generic branch).

use crate::math::{Transform, Vec3};
use crate::patterns::{self, PatternFn};
use lang::ast::{self, NormalMap, Pattern, PatternModifiers};
use lang::diag::Diagnostic;

/// The sampling tetrahedron (unit vectors).
const PYRAMID: [Vec3; 4] = [
    Vec3::new(0.942809041, -0.333333333, 0.0),
    Vec3::new(-0.471404521, -0.333333333, 0.816496581),
    Vec3::new(-0.471404521, -0.333333333, -0.816496581),
    Vec3::new(0.0, 1.0, 0.0),
];
/// Default `accuracy`.
const DELTA: f64 = 0.02;

#[derive(Clone, Debug)]
pub struct NormalFn {
    pattern: PatternFn,
    modifiers: PatternModifiers,
    /// Pattern space → world; `None` for the identity.
    transform: Option<Transform>,
    amount: f64,
    /// `accuracy`: the size of the sampling tetrahedron.
    delta: f64,
}

impl NormalFn {
    /// `None` (with a warning) for patterns the renderer cannot evaluate.
    pub fn compile(n: &ast::Normal, warnings: &mut Vec<Diagnostic>) -> Option<NormalFn> {
        if let Pattern::Solid(_) = n.pattern {
            return None;
        }
        let Some(pattern) = PatternFn::of(&n.pattern) else {
            warnings.push(Diagnostic::warning(
                format!(
                    "normal '{}' is not supported by the renderer; ignored",
                    patterns::keyword(&n.pattern)
                ),
                patterns::span(&n.pattern),
            ));
            return None;
        };
        if !matches!(n.map, NormalMap::None) {
            warnings.push(Diagnostic::warning(
                "normal_map and slope_map are not supported by the renderer; ignored",
                patterns::span(&n.pattern),
            ));
        }
        if n.modifiers.turbulence.is_some() {
            warnings.push(Diagnostic::warning(
                "turbulence is not supported by the renderer; ignored",
                None,
            ));
        }
        Some(NormalFn {
            pattern,
            modifiers: n.modifiers.clone(),
            transform: (!n.transform.is_identity()).then_some(n.transform),
            amount: n.amount,
            delta: if n.accuracy > 0.0 { n.accuracy } else { DELTA },
        })
    }

    /// The perturbed unit normal at world point `p` for unit normal `n`.
    pub fn perturb(&self, n: Vec3, p: Vec3) -> Vec3 {
        let (mut np, q) = match &self.transform {
            Some(t) => (t.inverse().normal(n).normalize(), t.inv_point(p)),
            None => (n, p),
        };
        // POV-Ray's fudge factor, compensated for a non-default accuracy.
        let scale = self.amount * -5.0 * DELTA / self.delta;
        for v in PYRAMID {
            np += v * (self.pattern.value(q + v * self.delta, &self.modifiers) * scale);
        }
        let nw = match &self.transform {
            Some(t) => t.normal(np.normalize()),
            None => np,
        };
        nw.normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn normal(pattern: Pattern, amount: f64) -> NormalFn {
        let n = ast::Normal {
            pattern,
            amount,
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
            ..Default::default()
        };
        NormalFn::compile(&n, &mut Vec::new()).unwrap()
    }

    #[test]
    fn constant_pattern_regions_leave_the_normal_alone() {
        // Inside a checker cell all four samples agree, so the tilt is along their sum (≈ 0).
        let f = normal(Pattern::Checker, 0.5);
        let n = f.perturb(Vec3::Y, Vec3::new(0.5, 0.5, 0.5));
        assert!((n - Vec3::Y).length() < 1e-6, "{n:?}");
    }

    #[test]
    fn gradient_tilts_against_its_direction() {
        let f = normal(Pattern::Gradient(Vec3::X), 0.5);
        let n = f.perturb(Vec3::Y, Vec3::new(0.5, 0.0, 0.0));
        assert!(n.x < -0.01 && (n.length() - 1.0).abs() < 1e-12, "{n:?}");
    }

    #[test]
    fn unsupported_patterns_warn() {
        let n = ast::Normal {
            pattern: Pattern::Unsupported {
                keyword: "bumps".into(),
                span: None,
            },
            amount: 0.5,
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
            ..Default::default()
        };
        let mut w = Vec::new();
        assert!(NormalFn::compile(&n, &mut w).is_none());
        assert!(w[0].message.contains("bumps"));
    }
}
