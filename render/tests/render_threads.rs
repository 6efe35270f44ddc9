//! Determinism: every scene of `scenes/manifest.toml` renders to the same pixels with one
//! worker thread and with two, antialiasing off, method 1 and method 2 (jittered).

mod corpus_support;
use corpus_support::{check_manifest_scenes, first_difference, pixels};
use render::{render, RenderOptions};

const W: u32 = 64;
const H: u32 = 48;

#[test]
fn manifest_scenes_render_identically_on_one_and_two_threads() {
    check_manifest_scenes(W, H, |scene| {
        let settings = [(None, 1), (Some(0.3), 1), (Some(0.3), 2)];
        settings
            .into_iter()
            .filter_map(|(antialias, aa_method)| {
                let run = |threads| {
                    let o = RenderOptions {
                        width: W,
                        height: H,
                        threads,
                        antialias,
                        aa_method,
                        ..RenderOptions::default()
                    };
                    pixels(&render(scene, &o).image, W, H)
                };
                let (x, y) = first_difference(&run(1), &run(2), W)?;
                Some(format!(
                    "(AA {antialias:?}, method {aa_method}): pixel {x},{y} differs"
                ))
            })
            .collect()
    });
}
