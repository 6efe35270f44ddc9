//! Expression replay must not change what a scene means: each case is parsed twice, once
//! replaying recorded expressions and once reading every expression from its tokens,
//! and the two must print, warn, fail and build the scene alike. The cases make the
//! replayed tokens mean something else on a later pass (an identifier that becomes a
//! vector, a string or a macro; a directive inside the expression; an operation that
//! starts to warn or fail), which is where a replay could go wrong.

use lang::{parse_str, ParseOptions, ParseOutput};

fn parse(src: &str, each_time: bool) -> ParseOutput {
    let opts = ParseOptions {
        read_expressions_each_time: each_time,
        ..Default::default()
    };
    parse_str("t.pov", src, &opts)
}

/// Parses `src` both ways, checks they agree, and returns the `#debug` output.
fn same_both_ways(src: &str) -> String {
    let replayed = parse(src, false);
    let read = parse(src, true);
    assert_eq!(replayed.observed(), read.observed(), "for:\n{src}");
    replayed.debug_output
}

const SCENE: &str = "camera { location -z look_at 0 } ";

#[test]
fn loop_arithmetic_matches() {
    let src = "#declare I = 0; #declare Acc = 0; #declare V = <0, 0, 0>;
        #while (I < 40)
          #declare V = V + <sin(I * 0.001), cos(I * 0.002), 0.5> * 0.000001;
          #declare Acc = Acc + sqrt(I) * 0.000001 + vlength(V) * 0.5;
          #declare I = I + 1;
        #end
        #debug concat(str(Acc, 0, 17), \" \", vstr(3, V, \",\", 0, 17))";
    let out = same_both_ways(src);
    assert!(out.starts_with("0.000"), "{out}");
}

#[test]
fn every_replayable_operation_matches() {
    let exprs = [
        "-I + +I * 2 - !I",
        "(I < 2) + (I <= 2) * 2 + (I = 2) * 4 + (I != 2) * 8 + (I >= 2) * 16 + (I > 2) * 32",
        "(I > 1 & I < 4) + (I < 1 | I > 4) * 2",
        "I > 2 ? I * 10 : -I",
        "<I, 2, 3>.y + <1, I, 3, 4>.t + <1, 2, 3, 4, I>.transmit + <I, 0.5, 0.2>.gray",
        "min(I, 3, 2.5) + max(I, 1) + pow(2, I) + mod(I * 7, 3)",
        "vdot(<I, 1, 2>, <3, I, 1>) + vlength(<I, I, 1>) + vlength(I)",
        "abs(-I) + int(I / 3) + floor(I / 2.5) + ceil(I / 2.5) + sqr(I) + exp(I / 10)",
        "bitwise_and(I, 3) + bitwise_or(I, 8) + bitwise_xor(I, 5)",
        "degrees(radians(I * 30)) + atan(I) + tanh(I) + pi * x.x + y.y + z.z",
        "true + yes + on + false + no + off + u.u + v.v + t.t",
        "select(I - 2, 1, 2, 3) + strlen(\"abc\") + I",
    ];
    for e in exprs {
        let src =
            format!("#for (I, 0, 5) #declare X = {e}; #debug concat(str(X, 0, 17), \" \") #end");
        same_both_ways(&src);
    }
}

#[test]
fn vectors_and_colours_match() {
    let src = "#declare C = rgb <0.2, 0.4, 0.6>;
        #for (I, 1, 4)
          #declare W = <I, 1, 2> * 2 + I - C;
          #declare Q = (W + <1, 2>) / <1, 2, 4>;
          #debug concat(vstr(5, W, \",\", 0, 17), \" \", vstr(3, Q, \",\", 0, 17), \" \")
        #end";
    same_both_ways(src);
}

#[test]
fn identifier_that_changes_kind_matches() {
    let src = "#declare A = 1;
        #for (I, 1, 4)
          #declare B = A * 2 + I;
          #debug concat(vstr(3, B + <0, 0, 0>, \",\", 0, 17), \" \")
          #if (I = 2) #declare A = <1, 2, 3>; #end
        #end";
    let out = same_both_ways(src);
    assert_eq!(
        out,
        "3.00000000000000000,3.00000000000000000,3.00000000000000000 \
         4.00000000000000000,4.00000000000000000,4.00000000000000000 \
         5.00000000000000000,7.00000000000000000,9.00000000000000000 \
         6.00000000000000000,8.00000000000000000,10.00000000000000000 "
    );
}

#[test]
fn identifier_that_becomes_a_macro_matches() {
    let src = "#declare F = 2;
        #for (I, 1, 3)
          #declare X = I + F;
          #debug concat(str(X, 0, 3), \" \")
          #if (I = 2) #undef F #macro F() 10 #end #end
        #end";
    // A macro is called with parentheses, so the third pass fails.
    assert_eq!(same_both_ways(src), "3.000 4.000 ");
    assert!(parse(src, false).scene.is_none());
}

#[test]
fn identifier_that_becomes_a_string_fails_alike() {
    let src = "#declare S = 1;
        #for (I, 1, 3)
          #declare X = S + I;
          #if (I = 2) #declare S = \"s\"; #end
        #end";
    let out = parse(src, false);
    assert!(out.scene.is_none());
    same_both_ways(src);
}

#[test]
fn vector_that_shrinks_fails_alike() {
    let src = "#declare V = <1, 2, 3>;
        #for (I, 1, 3)
          #declare X = V.z + I;
          #if (I = 2) #declare V = <1, 2>; #end
        #end";
    assert!(parse(src, false).scene.is_none());
    same_both_ways(src);
}

#[test]
fn warnings_and_errors_on_a_later_pass_match() {
    same_both_ways(&format!(
        "{SCENE} #for (I, 0, 4) #declare X = 1 / (I - 2); #debug str(X, 0, 3) #end"
    ));
    let sqrt = "#for (I, 0, 4) #declare X = sqrt(2 - I); #end";
    assert!(parse(sqrt, false).scene.is_none());
    same_both_ways(sqrt);
    let pow = "#for (I, -1, 1) #declare X = pow(I, I * I); #end";
    same_both_ways(pow);
    let float_arg = "#declare A = 1; #for (I, 0, 2) #declare X = sin(A); \
                     #declare A = <1, 2, 3>; #end";
    assert!(parse(float_arg, false).scene.is_none());
    same_both_ways(float_arg);
}

#[test]
fn directives_inside_expressions_match() {
    let src = "#for (I, 0, 3)
          #declare X = 1 + #if (I > 1) 2 #else 3 #end * I;
          #declare Y = X #if (I = 1) + 100 #end ;
          #declare Z = X #if (I = 2) * 2 #end #if (I = 3) ; #declare Z = Z + 1 #end ;
          #debug concat(str(X, 0, 1), \" \", str(Y, 0, 1), \" \", str(Z, 0, 1), \" \")
        #end";
    assert_eq!(
        same_both_ways(src),
        "1.0 1.0 1.0 4.0 104.0 4.0 5.0 5.0 10.0 7.0 7.0 8.0 "
    );
}

#[test]
fn macro_bodies_and_arguments_match() {
    let src = "#macro Lerp(A, B, T) ((1 - T) * (A) + (T) * (B)) #end
        #macro Smooth(T) (T * T * (3 - 2 * T)) #end
        #macro Wave(X) #local S = Smooth(X - floor(X)); Lerp(-1, 1, S) #end
        #macro Sq(X) X * X #end
        #declare Sum = 0;
        #for (I, 1, 30)
          #declare Sum = Sum + Wave(I / 7) + Lerp(0, 1, I / 30) + Sq(I) * 2 - Sq(I + 1);
          #declare A = Sq(I);
          #declare B = Sq(I) * 3;
          #declare C = Sq(I) + 1 < 50;
          #declare Sum = Sum + A + B + C;
        #end
        #debug str(Sum, 0, 17)";
    same_both_ways(src);
}

#[test]
fn by_reference_parameters_match() {
    let src = "#macro Inc(P, D) #declare P = P + D; #end
        #declare Q = 1;
        #for (I, 1, 5) Inc(Q, I * 2) #end
        #debug str(Q, 0, 3)";
    assert_eq!(same_both_ways(src), "31.000");
}

#[test]
fn while_conditions_and_nested_loops_match() {
    let src = "#declare I = 0; #declare N = 0;
        #while (I < 5)
          #declare J = 0;
          #while (J < I & J < 3) #declare J = J + 1; #declare N = N + I * J; #end
          #declare I = I + 1;
        #end
        #debug str(N, 0, 0)";
    same_both_ways(src);
}

#[test]
fn deprecated_identifiers_still_warn() {
    let src = "#declare deprecated \"old\" A = 1;
        #for (I, 1, 3) #declare X = A + I; #end";
    let out = parse(src, false);
    assert!(out.diagnostics.iter().any(|d| d.message == "old"));
    same_both_ways(src);
}

#[test]
fn version_and_clock_are_read_each_time() {
    let src = "#for (I, 1, 3) #declare X = version + clock + I; #debug str(X, 0, 2) \
               #version 3.5; #end";
    assert_eq!(same_both_ways(src), "4.705.506.50");
}

#[test]
fn scene_items_in_loops_match() {
    let src = format!(
        "{SCENE} #for (I, 0, 5) sphere {{ <I, I * 0.5, -I>, 0.1 + I / 10 \
         pigment {{ rgb <I / 5, 0.5, 1 - I / 5> }} translate I * y }} #end"
    );
    same_both_ways(&src);
}

#[test]
fn declarations_that_change_meaning_match() {
    // The declared name becomes a function: redeclaring it is an error.
    let function = "#declare F = 1; #for (I, 1, 3) #declare F = I * 2; \
                    #if (I = 2) #undef F #declare F = function { x } #end #end";
    assert!(parse(function, false).scene.is_none());
    same_both_ways(function);
    // The value becomes an object, then a number again.
    let object = format!(
        "{SCENE} #declare A = 1; #for (I, 1, 4) #declare B = A; \
         #if (I = 2) #declare A = sphere {{ 0, 1 }} #end #if (I = 3) #declare A = 5; #end \
         #end #debug str(B, 0, 1) object {{ sphere {{ 0, B }} }}"
    );
    assert_eq!(same_both_ways(&object), "5.0");
    // Before 3.5 the semicolon is optional.
    let version = "#for (I, 1, 4) #declare X = I * 2; #debug str(X, 0, 0) \
                   #if (I = 2) #version 3.1; #end #end";
    assert_eq!(same_both_ways(version), "2468");
    // Locals in a macro called from a loop, and a local that shadows a global.
    let locals = "#declare S = 0; #macro M(A) #local T = A * 2; #local S = T + 1; S #end \
                  #for (I, 1, 5) #declare S = S + M(I); #end #debug str(S, 0, 0)";
    same_both_ways(locals);
}
