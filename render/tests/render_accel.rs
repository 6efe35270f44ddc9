//! The acceleration structure only changes speed: every scene of `scenes/manifest.toml`
//! renders to the same pixels with `--accel none`, `grid` and `bvh`.

mod corpus_support;
use corpus_support::{check_manifest_scenes, first_difference, pixels};
use render::accel::AccelKind;
use render::{render, RenderOptions};

const W: u32 = 64;
const H: u32 = 48;

#[test]
fn manifest_scenes_render_identically_with_every_accel() {
    check_manifest_scenes(W, H, |scene| {
        let run = |accel| {
            let o = RenderOptions {
                width: W,
                height: H,
                threads: 2,
                accel,
                ..RenderOptions::default()
            };
            pixels(&render(scene, &o).image, W, H)
        };
        let bvh = run(AccelKind::Bvh);
        [AccelKind::Grid, AccelKind::None]
            .into_iter()
            .filter_map(|accel| {
                let (x, y) = first_difference(&bvh, &run(accel), W)?;
                Some(format!("({accel:?}): pixel {x},{y} differs from bvh"))
            })
            .collect()
    });
}

const CROWD: &str = "#version 3.7;
        camera { location <0, 30, -60> look_at <0, 0, 0> }
        light_source { <20, 80, -40> rgb 1 }
        plane { y, 0 pigment { rgb 0.8 } }
        #declare R = seed(7);
        #for (I, 0, 1999)
          sphere { <rand(R)*80-40, rand(R)*4, rand(R)*80-40>, 0.3 + rand(R)*0.6
                   pigment { rgb <rand(R), rand(R), rand(R)> } finish { reflection 0.2 } }
        #end";

fn crowd(accel: AccelKind) -> render::RenderResult {
    let opts = lang::ParseOptions::default();
    let scene = lang::parse_str("crowd.pov", CROWD, &opts)
        .scene
        .expect("parses");
    let o = RenderOptions {
        width: W,
        height: H,
        threads: 2,
        accel,
        ..RenderOptions::default()
    };
    render(&scene, &o)
}

/// A crowd of small spheres fills many grid cells and BVH levels.
#[test]
fn a_crowd_of_spheres_renders_identically_with_every_accel() {
    let bvh = pixels(&crowd(AccelKind::Bvh).image, W, H);
    for accel in [AccelKind::Grid, AccelKind::None] {
        let other = pixels(&crowd(accel).image, W, H);
        assert_eq!(first_difference(&bvh, &other, W), None, "{accel:?}");
    }
}

/// The statistics show what the structure saves: the BVH makes far fewer bounding-box
/// tests than testing every object's box, and both skip most sphere tests.
#[test]
fn statistics_count_the_bounding_box_tests_each_structure_makes() {
    use render::stats::ShapeKind::{BoundingBox, Sphere};
    let (bvh, none) = (crowd(AccelKind::Bvh).stats, crowd(AccelKind::None).stats);
    assert_eq!(bvh.primary_rays, none.primary_rays);
    assert!(
        bvh.tests(BoundingBox) * 10 < none.tests(BoundingBox),
        "bvh {} vs none {} box tests",
        bvh.tests(BoundingBox),
        none.tests(BoundingBox)
    );
    for st in [&bvh, &none] {
        assert!(
            st.hits(BoundingBox) >= st.tests(Sphere),
            "a sphere is tested only inside its box"
        );
    }
    // Every query skips nearly all of the 2000 spheres with either structure.
    let queries = none.total_rays();
    assert!(
        none.objects_skipped > queries * 1900,
        "{}",
        none.objects_skipped
    );
    assert!(bvh.tests(Sphere) <= none.tests(Sphere));
}
