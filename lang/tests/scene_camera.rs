//! Camera resolution against the brief's formulas (§4.1–§4.5): defaults, angle, look_at with
//! the handedness quirk, the orthographic resize, transforms applied last, identifiers.

use lang::ast::{Camera, CameraKind};
use lang::math::Vec3;

fn camera(src: &str) -> Camera {
    let out = lang::parse_str(
        "cam.pov",
        &format!("{src}\nsphere {{ 0, 1 }}"),
        &Default::default(),
    );
    let errors: Vec<_> = out
        .diagnostics
        .iter()
        .filter(|d| d.severity == lang::diag::Severity::Error)
        .map(|d| d.message.clone())
        .collect();
    assert!(errors.is_empty(), "{errors:?}");
    out.scene.expect("a scene").camera
}

fn warnings(src: &str) -> Vec<String> {
    let out = lang::parse_str(
        "cam.pov",
        &format!("{src}\nsphere {{ 0, 1 }}"),
        &Default::default(),
    );
    out.diagnostics.iter().map(|d| d.message.clone()).collect()
}

fn error(src: &str) -> String {
    let out = lang::parse_str("cam.pov", src, &Default::default());
    assert!(out.scene.is_none(), "{src} must fail");
    out.diagnostics.last().expect("an error").message.clone()
}

fn close(a: Vec3, b: Vec3) {
    assert!((a - b).length() < 1e-9, "{a:?} != {b:?}");
}

#[test]
fn no_camera_gives_the_default() {
    let c = camera("");
    assert_eq!(c.kind, CameraKind::Perspective);
    close(c.location, Vec3::ZERO);
    close(c.direction, Vec3::Z);
    close(c.right, Vec3::new(1.33, 0.0, 0.0));
    close(c.up, Vec3::Y);
}

#[test]
fn angle_sets_direction_length_from_right() {
    let c = camera("camera { angle 90 right x*2 }");
    // |direction| = 0.5*|right| / tan(angle/2) = 1 / tan(45°) = 1.
    close(c.direction, Vec3::Z);
    let c = camera("camera { angle 60 }");
    close(c.direction, Vec3::Z * (0.665 / 30f64.to_radians().tan()));
}

#[test]
fn modifiers_apply_in_fixed_order() {
    let a = camera("camera { location <1,2,-3> look_at <0,1,0> angle 50 right x*1.5 }");
    let b = camera("camera { right x*1.5 angle 50 look_at <0,1,0> location <1,2,-3> }");
    close(a.location, b.location);
    close(a.direction, b.direction);
    close(a.right, b.right);
    close(a.up, b.up);
}

#[test]
fn look_at_keeps_lengths_and_builds_the_basis_from_sky() {
    let c = camera("camera { location <0,0,-5> look_at <5,0,0> }");
    let d = Vec3::new(1.0, 0.0, 1.0).normalize();
    close(c.direction, d);
    close(c.right, Vec3::Y.cross(d).normalize() * 1.33);
    close(c.up, d.cross(Vec3::Y.cross(d).normalize()));
    let c = camera("camera { location 0 sky x look_at z*3 }");
    close(c.right, Vec3::new(0.0, -1.33, 0.0));
    close(c.up, Vec3::X);
}

#[test]
fn up_parallel_to_direction_mirrors_the_image() {
    // Brief §4.4: (up × direction)·right is 0 here, so right is negated.
    let c = camera("camera { location <0,10,0> look_at 0 up z right x }");
    close(c.direction, -Vec3::Y);
    close(c.right, Vec3::new(-1.0, 0.0, 0.0));
    let c = camera("camera { location <0,10,0> look_at 0 up z right x direction -y }");
    close(c.right, Vec3::X);
}

#[test]
fn negative_right_keeps_its_handedness() {
    let c = camera("camera { right -x*1.33 look_at <0,0,5> }");
    close(c.right, Vec3::new(-1.33, 0.0, 0.0));
}

#[test]
fn looking_along_sky_keeps_the_right_vector_with_a_warning() {
    let w = warnings("camera { location 0 look_at y*2 }");
    assert!(
        w.iter()
            .any(|m| m.starts_with("Camera location to look_at direction and sky")),
        "{w:?}"
    );
    let c = camera("camera { location 0 look_at y*2 }");
    close(c.direction, Vec3::Y);
    close(c.right, Vec3::new(1.33, 0.0, 0.0));
    close(c.up, -Vec3::Z);
}

#[test]
fn orthographic_resizes_unless_right_or_up_given() {
    // Default look_at <0,0,1>: |look_at - location| = 3, |direction| = 1.
    let c = camera("camera { orthographic location <0,0,-2> }");
    assert_eq!(c.kind, CameraKind::Orthographic);
    close(c.right, Vec3::new(3.99, 0.0, 0.0));
    close(c.up, Vec3::new(0.0, 3.0, 0.0));
    let c = camera("camera { orthographic location <0,0,-10> right x*16 up y*8 direction z }");
    close(c.right, Vec3::new(16.0, 0.0, 0.0));
    close(c.up, Vec3::new(0.0, 8.0, 0.0));
    // An angle forces the resize even with explicit vectors.
    let c = camera("camera { orthographic location <0,0,-4> look_at 0 right x up y angle 90 }");
    let k = 4.0 / 0.5;
    close(c.right, Vec3::X * k);
    close(c.up, Vec3::Y * k);
}

#[test]
fn transforms_apply_last() {
    let c = camera("camera { translate x*2 location <0,0,-5> rotate y*90 }");
    close(c.location, Vec3::new(-5.0, 0.0, -2.0));
    close(c.direction, Vec3::new(1.0, 0.0, 0.0));
    close(c.right, Vec3::new(0.0, 0.0, -1.33));
}

#[test]
fn camera_identifier_takes_transforms_only() {
    let c = camera("#declare C = camera { location <0,0,-5> }\ncamera { C translate y }");
    close(c.location, Vec3::new(0.0, 1.0, -5.0));
    let e = error("#declare C = camera { location <0,0,-5> }\ncamera { C angle 30 }");
    assert_eq!(e, "No matching } in 'camera', angle found instead");
}

#[test]
fn camera_errors_and_warnings() {
    assert_eq!(
        error("camera { location 0 look_at 0 }"),
        "Camera location and look_at point must be different."
    );
    assert_eq!(
        error("camera { angle 180 }"),
        "Viewing angle has to be smaller than 180 degrees."
    );
    assert_eq!(
        error("camera { location 0 orthographic }"),
        "Expected 'perspective camera modifier', orthographic found instead"
    );
    let w = warnings("camera { location 0 }\ncamera { location 1 }");
    assert!(w
        .iter()
        .any(|m| m == "More than one camera in scene. Ignoring previous camera(s)."));
    let w = warnings("camera { up <0,1,1> }");
    assert!(w
        .iter()
        .any(|m| m.starts_with("Camera vectors are not perpendicular.")));
}

#[test]
fn before_3_5_items_apply_in_written_order() {
    // `angle` uses the `right` of the moment: the default 1.33, not the later x*2.
    let c = camera("#version 3.1;\ncamera { angle 90 right x*2 }");
    close(c.direction, Vec3::Z * 0.665);
    close(c.right, Vec3::X * 2.0);
    // Transforms apply at once, so a later location is not moved.
    let c = camera("#version 3.1;\ncamera { translate x location <0,0,-5> }");
    close(c.location, Vec3::new(0.0, 0.0, -5.0));
    // An identifier may take any item.
    let c = camera("#version 3.1;\n#declare C = camera { location y }\ncamera { C angle 90 }");
    close(c.location, Vec3::Y);
    close(c.direction, Vec3::Z * 0.665);
}
