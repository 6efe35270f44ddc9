//! Materials: an object's compiled texture layers (top layer first), its optional
//! interior texture, and whether it is fully opaque (opaque objects block shadow rays
//! without evaluating their pigment).

use crate::normal::NormalFn;
use crate::pigment::Pigment;
use lang::ast::{self, Finish};
use lang::diag::Diagnostic;

#[derive(Clone, Debug)]
pub struct Layer {
    pub pigment: Pigment,
    pub normal: Option<NormalFn>,
    pub finish: Finish,
}

#[derive(Clone, Debug)]
pub struct Material {
    pub layers: Vec<Layer>,
    /// Used when the ray hits the back of the surface.
    pub interior_layers: Option<Vec<Layer>>,
    pub opaque: bool,
}

impl Material {
    /// The default texture: black pigment, default finish.
    pub fn default_texture() -> Vec<ast::Texture> {
        vec![ast::Texture {
            pigment: ast::Pigment::solid(ast::Colour::BLACK),
            normal: None,
            finish: Finish::default(),
            pattern: None,
        }]
    }

    pub fn compile(
        texture: &[ast::Texture],
        interior: Option<&[ast::Texture]>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Material {
        let layers = compile_layers(texture, warnings);
        let interior_layers = interior.map(|t| compile_layers(t, warnings));
        let opaque = layers.iter().all(|l| l.pigment.is_opaque())
            && interior_layers
                .as_ref()
                .is_none_or(|ls| ls.iter().all(|l| l.pigment.is_opaque()));
        Material {
            layers,
            interior_layers,
            opaque,
        }
    }

    /// The layers seen from the front (`back == false`) or the back of the surface.
    pub fn layers(&self, back: bool) -> &[Layer] {
        match (&self.interior_layers, back) {
            (Some(inner), true) => inner,
            _ => &self.layers,
        }
    }
}

fn compile_layers(texture: &[ast::Texture], warnings: &mut Vec<Diagnostic>) -> Vec<Layer> {
    let default;
    let texture = if texture.is_empty() {
        default = Material::default_texture();
        &default[..]
    } else {
        texture
    };
    texture
        .iter()
        .map(|t| {
            if t.finish.irid > 0.0 && t.finish.irid_turbulence != 0.0 {
                warnings.push(Diagnostic::warning(
                    "irid turbulence needs POV-Ray's noise, which is not supported; ignored",
                    None,
                ));
            }
            if t.pattern.is_some() {
                warnings.push(Diagnostic::warning(
                    "patterned textures (texture_map, checker texture …) are not supported; ignored",
                    None,
                ));
            }
            if t.finish.crand > 0.0 {
                warnings.push(Diagnostic::warning(
                    "finish crand is not supported; ignored",
                    None,
                ));
            }
            Layer {
                pigment: Pigment::compile(&t.pigment, warnings),
                normal: t
                    .normal
                    .as_ref()
                    .and_then(|n| NormalFn::compile(n, warnings)),
                finish: t.finish,
            }
        })
        .collect()
}
