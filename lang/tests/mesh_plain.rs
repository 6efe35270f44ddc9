//! The mesh2 lists read runs of literal vectors straight from the tokens; these tests check
//! that doing so changes nothing. Each scene is parsed twice: once as written, and once
//! with a unary `+` before every component of every literal vector (which changes no value
//! but keeps the fast path out), so that the interpreter reads them all. Both must give the same mesh and the same diagnostics.

use lang::ast::Shape;

/// The mesh (its `Debug` form: every f64 printed so that distinct values differ) and the
/// diagnostic messages of `src`.
fn mesh_and_messages(src: &str) -> (String, Vec<String>) {
    let out = lang::parse_str("t.pov", src, &Default::default());
    let messages = out.diagnostics.iter().map(|d| d.message.clone()).collect();
    let mesh = out.scene.and_then(|s| match &s.objects.first()?.shape {
        Shape::Mesh(m) => Some(format!("{:?} {:?} {:?}", m.data, m.uv, m.inside_vector)),
        _ => None,
    });
    (mesh.unwrap_or_default(), messages)
}

/// Parses the scene `make` writes with `v` as the writer of a literal vector, both ways.
fn assert_same(make: impl Fn(&dyn Fn(&str) -> String) -> String) {
    let plain = make(&|v| v.to_string());
    let interpreted = make(&|v| v.replacen('<', "<+", 1).replace(',', ",+"));
    assert_ne!(plain, interpreted);
    let (a, b) = (mesh_and_messages(&plain), mesh_and_messages(&interpreted));
    assert!(!a.0.is_empty(), "no mesh: {:?}", a.1);
    assert_eq!(a, b);
}

#[test]
fn literal_vectors_among_directives_macros_and_expressions() {
    assert_same(|p| {
        format!(
            "#declare V = <1, 2, 3>;
            #macro M(A) <A, -A, 0.5>, #end
            mesh2 {{
              vertex_vectors {{ 13,
                {}, {}, V, {}, M(7) {} <1, 2, 3> * 2, {}
                #if (1) {}, #end
                #declare I = 0; #while (I < 2) {}, #declare I = I + 1; #end
                {} {}, }}
              normal_vectors {{ 3, {}, {}, {}, }}
              uv_vectors {{ 2, {}, <0.25, 0.5> }}
              texture_list {{ 2, texture {{ pigment {{ rgb x }} }} texture {{ pigment {{ rgb y }} }} }}
              face_indices {{ 6, {}, {}, 1, {}, 0, 1, {}, V {}, }}
              uv_indices {{ 6, {}, {}, {}, {}, {}, {} }}
              normal_indices {{ 6, {}, {}, {}, {}, {}, {} }}
            }}",
            p("<-5.0000,0.3318,-4.0000>"),
            p("<.5, 1e-3, 2.5E+2>"),
            p("<- 3, 4, 1e308>"),
            p("<1, 2>"),
            p("<0.1, 0.2, 0.3>"),
            p("<0.7, -0.7, 0.7>"),
            p("<1.5, -2.5, 3.5>"),
            p("<-0, 1.234567890123456789, 3>"),
            p("<9.87654321e-5, 123456789012345678901234567890, 0.3>"),
            p("<0, 0, 0>"),
            p("<1, -2, 3>"),
            p("<0, 1e-11, 0>"),
            p("<0.75, 1, 0>"),
            p("<0, 1, 2>"),
            p("<1, 2, 3>"),
            p("<2, 3, 4>"),
            p("<3.7, 4, 5>"),
            p("<6, 7, 8>"),
            p("<0, 1, 0>"),
            p("<1, 1, 1>"),
            p("<0, 0, 1>"),
            p("<1, 0, 0>"),
            p("<0, 1, 1>"),
            p("<1, 1, 0>"),
            p("<0, 1, 2>"),
            p("<2, 1, 0>"),
            p("<1, 1, 1>"),
            p("<0, 0, 0>"),
            p("<2, 2, 1>"),
            p("<1, 0, 2>"),
        )
    });
}

#[test]
fn a_streamed_file_gives_the_same_mesh() {
    // Over a megabyte, so the file is lexed a chunk at a time and vectors straddle chunks;
    // every seventh face has a texture index.
    assert_same(|p| {
        let (columns, rows) = (150, 120);
        let mut s = String::from("mesh2 { vertex_vectors { ");
        s += &format!("{},\n", (columns + 1) * (rows + 1));
        for r in 0..=rows {
            for c in 0..=columns {
                let (x, z) = (c as f64 / 7.0 - 5.0, r as f64 / 3.0 - 4.0);
                let y = ((c * 7 + r * 13) % 17) as f64 / 17.0;
                let v = p(&format!("<{x:.6},{y:.6},{z:.6}>"));
                s += &match (c + r) % 50 {
                    // In a loop, read twice: the vectors must then stay tokens.
                    _ if c == 0 && r == rows / 2 => {
                        format!("#declare I = 0; #while (I < 2) #if (I = 1) {v}, #end #declare I = I + 1; #end")
                    }
                    // Spaces, comments and a directive between the vectors.
                    0 => p(&format!("< - {x:.3} /* a */ ,{y:e} // b\n, {z}\t>")) + " ,",
                    1 => v + ", #declare Q = 1;",
                    _ => v + ",",
                };
            }
        }
        s += "}\ntexture_list { 1, texture { pigment { rgb 1 } } }\nface_indices { ";
        s += &format!("{},\n", 2 * columns * rows);
        for r in 0..rows {
            for c in 0..columns {
                let a = r * (columns + 1) + c;
                let b = a + columns + 1;
                s += &p(&format!("<{a},{},{b}>", a + 1));
                s += if (r + c) % 7 == 0 { ", 0," } else { "," };
                s += &p(&format!("<{},{},{b}>", a + 1, b + 1));
                s += ",";
            }
        }
        s += "}\n}\n";
        assert!(s.len() > 1 << 20);
        s
    });
}

#[test]
fn a_bad_index_is_reported_at_its_vector() {
    let src = "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }
                 face_indices { 2, <0,1,2>, <0,1,3>, } }";
    let out = lang::parse_str("t.pov", src, &Default::default());
    let d = out.diagnostics.last().expect("an error");
    assert_eq!(d.message, "Mesh index out of range in 'face_indices'.");
    let at = src.find("<0,1,3>").unwrap() as u32;
    assert_eq!(d.span.map(|s| s.start), Some(at));
}

#[test]
fn vectors_in_a_loop_of_a_streamed_file_are_read_again() {
    // A loop body longer than a lexed chunk, in a file streamed for its long comment: the
    // second pass must find every vector of the first.
    assert_same(|p| {
        let mut s = format!("/*{}*/\n", "c".repeat(1 << 20));
        s += "mesh2 { vertex_vectors { 6003, <0,0,0>, <1,0,0>, <0,1,0>,\n";
        s += "#declare I = 0; #while (I < 2)\n";
        for k in 0..3000 {
            s += &p(&format!("<{}, {}.5, -{}>", k, k % 7, k % 3));
            s += ",";
        }
        s += "#declare I = I + 1; #end }\nface_indices { 1, <0,1,2> } }\n";
        s
    });
}
