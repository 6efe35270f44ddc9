//! `blob { [threshold T] components… [object modifiers] }` (POV-Ray's `Parse_Blob` and
//! `Parse_Blob_Element_Mods`): `sphere { C, R, [strength] S mods }`,
//! `cylinder { A, B, R, [strength] S mods }` and the old `component S, R, C`. A
//! component's mods are its transforms and its own texture, pigment, normal or finish.
//! `sturm` and `hierarchy` are object modifiers, read with the others.

use super::objects::{new_object, parse_object_mods};
use super::texture::{
    default_texture, link_textures, parse_pnf_block, parse_texture, transform_textures,
};
use super::tokens::{close, comma, open, peek_keyword};
use super::transform::parse_transform_item;
use crate::ast::{Blob, BlobComponent, BlobShape, Object, Shape};
use crate::math::Transform;
use crate::parser::{PResult, Parser};
use crate::source::Span;

const EPSILON: f64 = 1e-10;
/// POV-Ray's limit on components, counting a cylinder as three.
const MAX_COMPONENTS: usize = 1_000_000;

/// The blob after its keyword and `{`, up to and including its closing `}`.
pub fn parse_blob(p: &mut Parser, span: Span) -> PResult<Object> {
    let mut blob = Blob {
        threshold: 1.0,
        components: Vec::new(),
        sturm: false,
        hierarchy: true,
    };
    let mut count = 0;
    while let Some(kw) = peek_keyword(p)? {
        let at = p.peek()?.span;
        let component = match kw {
            "threshold" => {
                p.next()?;
                blob.threshold = p.parse_float()?;
                continue;
            }
            "component" => {
                p.next()?;
                parse_old_component(p)?
            }
            "sphere" | "cylinder" => {
                p.next()?;
                open(p, kw)?;
                let mut c = parse_component_head(p, kw, at)?;
                parse_component_mods(p, &mut c, kw)?;
                c
            }
            _ => break,
        };
        count += match component.shape {
            BlobShape::Sphere { .. } => 1,
            BlobShape::Cylinder { .. } => 3,
        };
        if count >= MAX_COMPONENTS {
            let msg = "There are more than the maximum supported components in a blob.";
            return Err(p.error(msg, at));
        }
        blob.components.push(component);
    }
    if blob.components.is_empty() {
        let at = p.peek()?.span;
        return Err(p.error("Need at least one component in a blob.", at));
    }
    let mut obj = new_object(Shape::Blob(Box::new(blob)), span);
    parse_object_mods(p, &mut obj, "blob")?;
    Ok(obj)
}

fn component(shape: BlobShape, strength: f64) -> BlobComponent {
    BlobComponent {
        shape,
        strength,
        transform: None,
        texture: Vec::new(),
    }
}

/// `component STRENGTH, RADIUS, CENTER` (keyword consumed).
fn parse_old_component(p: &mut Parser) -> PResult<BlobComponent> {
    let strength = p.parse_float()?;
    comma(p)?;
    let radius = p.parse_float()?;
    comma(p)?;
    let center = p.parse_vector()?;
    Ok(component(BlobShape::Sphere { center, radius }, strength))
}

/// The parameters of a `sphere` or `cylinder` component, after its `{`.
fn parse_component_head(p: &mut Parser, kw: &str, at: Span) -> PResult<BlobComponent> {
    let shape = if kw == "sphere" {
        let center = p.parse_vector()?;
        comma(p)?;
        BlobShape::Sphere {
            center,
            radius: p.parse_float()?,
        }
    } else {
        let base = p.parse_vector()?;
        comma(p)?;
        let apex = p.parse_vector()?;
        comma(p)?;
        if (apex - base).length() < EPSILON {
            return Err(p.error("Degenerate cylindrical component in blob.", at));
        }
        BlobShape::Cylinder {
            base,
            apex,
            radius: p.parse_float()?,
        }
    };
    comma(p)?;
    p.eat_keyword("strength")?;
    Ok(component(shape, p.parse_float()?))
}

/// A component's transforms and appearance, up to and including its `}`.
fn parse_component_mods(p: &mut Parser, c: &mut BlobComponent, kw: &str) -> PResult<()> {
    loop {
        let next = peek_keyword(p)?;
        if let Some(t) = parse_transform_item(p)? {
            transform_component(c, next, &t);
            continue;
        }
        match next {
            Some("texture") => {
                p.next()?;
                let layers = parse_texture(p)?;
                link_textures(&mut c.texture, layers);
            }
            Some("pigment" | "normal" | "finish") => {
                // As on objects, these modify a plain texture, or a fresh default one put
                // on top of a patterned texture.
                if c.texture.first().is_none_or(|t| t.pattern.is_some()) {
                    let fresh = vec![default_texture(p)];
                    link_textures(&mut c.texture, fresh);
                }
                parse_pnf_block(p, &mut c.texture[0])?;
            }
            _ => break,
        }
    }
    close(p, kw)
}

/// POV-Ray moves a plain sphere component's centre and radius for translations, rotations
/// and uniform scales, and turns it into an ellipsoid (with a transform) for anything
/// else; once it has a transform, everything composes onto it. The component's texture
/// follows either way. `kw` is the transform's keyword.
fn transform_component(c: &mut BlobComponent, kw: Option<&str>, t: &Transform) {
    transform_textures(&mut c.texture, t);
    let m = &t.m;
    let radius_factor = match kw {
        Some("translate" | "rotate") => Some(1.0),
        Some("scale") if m[0][0] == m[1][1] && m[0][0] == m[2][2] => Some(m[0][0].abs()),
        _ => None,
    };
    if let (BlobShape::Sphere { center, radius }, None, Some(k)) =
        (&mut c.shape, &c.transform, radius_factor)
    {
        *center = t.point(*center);
        *radius *= k;
        return;
    }
    c.transform = Some(c.transform.unwrap_or(Transform::IDENTITY).then(t));
}

/// The blob's transforms reach its components' textures too (POV-Ray's `Transform_Blob`).
pub fn transform_component_textures(blob: &mut Blob, t: &Transform) {
    for c in &mut blob.components {
        transform_textures(&mut c.texture, t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;
    use crate::scene::test_error as error;

    fn blob(src: &str) -> Blob {
        match &super::super::test_scene(src).objects[0].shape {
            Shape::Blob(b) => (**b).clone(),
            s => panic!("{s:?}"),
        }
    }

    #[test]
    fn reads_threshold_components_and_flags() {
        let b = blob(
            "blob { threshold 0.6 sphere { <1,0,0>, 2, strength 1.5 } \
             cylinder { 0, y, 0.5, -1 } component 2, 3, <0,0,1> sturm hierarchy off }",
        );
        assert_eq!(b.threshold, 0.6);
        assert!(b.sturm && !b.hierarchy);
        assert_eq!(b.components.len(), 3);
        assert_eq!(
            b.components[0].shape,
            BlobShape::Sphere {
                center: Vec3::X,
                radius: 2.0
            }
        );
        assert_eq!(b.components[0].strength, 1.5);
        assert_eq!(b.components[1].strength, -1.0);
        assert!(
            matches!(b.components[1].shape, BlobShape::Cylinder { radius, .. } if radius == 0.5)
        );
        assert_eq!(
            b.components[2].shape,
            BlobShape::Sphere {
                center: Vec3::Z,
                radius: 3.0
            }
        );
        assert!(!b.multi_textured());
    }

    #[test]
    fn simple_sphere_moves_fold_into_centre_and_radius() {
        let b = blob("blob { sphere { x, 1, 1 scale 2 translate y rotate 90*y } }");
        let c = &b.components[0];
        assert!(c.transform.is_none());
        let BlobShape::Sphere { center, radius } = c.shape else {
            panic!()
        };
        assert!(
            (center - Vec3::new(0.0, 1.0, -2.0)).length() < 1e-12,
            "{center:?}"
        );
        assert_eq!(radius, 2.0);
        let b = blob("blob { sphere { x, 1, 1 scale <1,2,1> translate y } }");
        let c = &b.components[0];
        let t = c.transform.expect("an ellipsoid");
        assert!((t.point(Vec3::Y) - Vec3::new(0.0, 3.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn component_textures_follow_component_and_blob_transforms() {
        let b = blob("blob { sphere { 0, 1, 1 pigment { rgb 1 } translate x } translate y }");
        assert!(b.multi_textured());
        let t = b.components[0].texture[0].pigment.transform;
        assert!((t.point(Vec3::ZERO) - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn bad_blobs_are_pov_ray_errors() {
        assert_eq!(
            error("blob { threshold 1 }"),
            "Need at least one component in a blob."
        );
        assert_eq!(
            error("blob { cylinder { x, x, 1, 1 } }"),
            "Degenerate cylindrical component in blob."
        );
    }
}
