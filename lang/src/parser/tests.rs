//! Unit tests of the interpreter through the token expansion driver (`crate::expand_str`),
//! which runs directives and macros with no scene items recognised.

use crate::{expand_str, Expansion, ParseOptions};

fn run(src: &str) -> Expansion {
    expand_str("t.pov", src, &ParseOptions::default())
}

/// The `#debug` output of `src`, which must parse without error.
fn debug(src: &str) -> String {
    let e = run(src);
    if let Some(d) = e
        .diagnostics
        .iter()
        .find(|d| d.severity == crate::diag::Severity::Error)
    {
        panic!("unexpected error: {}", d.message);
    }
    e.debug_output
}

/// `#debug` of one expression at 10 decimals.
fn eval(expr: &str) -> String {
    debug(&format!("#debug str({expr},0,10)"))
}

/// The fatal error message of `src`.
fn error(src: &str) -> String {
    let e = run(src);
    let d = e.diagnostics.last().expect("an error");
    assert_eq!(d.severity, crate::diag::Severity::Error, "{}", d.message);
    d.message.clone()
}

#[test]
fn arithmetic_precedence_and_unary() {
    assert_eq!(eval("3*-2"), "-6.0000000000");
    assert_eq!(eval("2- -3"), "5.0000000000");
    assert_eq!(eval("2 + (1<2)*3"), "5.0000000000");
    assert_eq!(eval("-<1,2,3>.y"), "-2.0000000000");
    assert_eq!(eval("(0 ? 5 : 7)"), "7.0000000000");
    assert_eq!(eval("(2 = 2.0000000000001)"), "1.0000000000");
    assert_eq!(eval("(1 & 0 | 1)"), "1.0000000000");
    // Every level is left-associative, and looser levels take the tighter ones whole.
    assert_eq!(eval("10 - 4 - 3 + 12 / 3 / 2"), "5.0000000000");
    assert_eq!(eval("(0 < 5 < 360)"), "1.0000000000");
    assert_eq!(eval("(5 > 3 > 0.5)"), "1.0000000000");
    assert_eq!(eval("(1 + 2 * 3 = 7 & 2 < 1 + 2 | 0)"), "1.0000000000");
    assert_eq!(eval("(0 | 0 & 1 ? 4 : 2 * 3)"), "6.0000000000");
    // A string comparison is a comparison operand of its own: `&` may follow it.
    assert_eq!(eval("(\"a\" < \"b\" & 2 > 1)"), "1.0000000000");
    assert!(error("#declare A = (\"a\" = \"a\" = 1);").contains("')'"));
}

#[test]
fn division_by_zero_is_positive_huge_like_povray() {
    // povray 3.7.0.10 prints "inf inf inf" for -1/0, 0/0 and 1/0, and "-inf" for -(1/0).
    assert_eq!(eval("-1/0"), "inf");
    assert_eq!(eval("0/0"), "inf");
    assert_eq!(eval("-(1/0)"), "-inf");
}

#[test]
fn vector_promotion() {
    assert_eq!(
        debug("#declare V = <1,2> + <1,2,3>; #debug vstr(3, V, \",\", 0, 1)"),
        "2.0,4.0,3.0"
    );
    assert_eq!(debug("#debug vstr(3, <1,2,3>*2 + 1, \",\", 0, 0)"), "3,5,7");
    assert_eq!(debug("#debug vstr(3, x*2+y*3, \",\", 0, 0)"), "2,3,0");
    assert_eq!(eval("t.t"), "1.0000000000");
}

#[test]
fn colours_use_five_terms() {
    assert_eq!(
        debug("#declare C = color 0.5; #debug vstr(5, C, \",\", 0, 2)"),
        "0.50,0.50,0.50,0.50,0.50"
    );
    assert_eq!(
        debug("#declare C = rgb 0.5 transmit 0.25; #debug vstr(5, C, \",\", 0, 2)"),
        "0.50,0.50,0.50,0.00,0.25"
    );
    assert_eq!(
        debug("#declare C = rgbt <1,0,0,0.5>; #debug str(C.transmit,0,1)"),
        "0.5"
    );
    assert_eq!(
        debug("#declare C = rgb <1,0.5,0>; #debug str(C.gray,0,4)"),
        "0.5915"
    );
}

#[test]
fn float_functions() {
    assert_eq!(eval("int(-2.5)"), "-2.0000000000");
    assert_eq!(eval("div(7,2)"), "3.0000000000");
    assert_eq!(eval("mod(-7,2)"), "-1.0000000000");
    assert_eq!(eval("select(-1, 1, 2, 3)"), "1.0000000000");
    assert_eq!(eval("select(0, 1, 2, 3)"), "2.0000000000");
    assert_eq!(eval("select(0, 1, 2)"), "2.0000000000");
    assert_eq!(eval("max(1, 5, 3)"), "5.0000000000");
    assert_eq!(eval("bitwise_xor(6, 3)"), "5.0000000000");
    assert_eq!(eval("vdot(x, <2,3,4>)"), "2.0000000000");
    assert_eq!(eval("vlength(vcross(x, y) * 3)"), "3.0000000000");
    assert_eq!(eval("strlen(\"abc\") + asc(\"A\")"), "68.0000000000");
}

#[test]
fn rand_is_the_pov_lcg() {
    assert_eq!(
        debug("#declare R = seed(1); #debug str(rand(R),0,10) #debug str(rand(R),0,10)"),
        "0.42199287530.4871211982"
    );
}

#[test]
fn strings() {
    assert_eq!(
        debug(r#"#debug concat("a", str(1.5,5,2), chr(66), substr("hello",2,3))"#),
        "a 1.50Bell"
    );
    assert_eq!(
        debug(r#"#debug strupr("abc") #debug "x\ty\n""#),
        "ABCx\ty\n"
    );
    assert_eq!(debug(r#"#debug str(2,-5,1)"#), "002.0");
    assert!(error(r#"#debug "\q""#).contains("Illegal escape"));
}

#[test]
fn conditionals_skip_false_branches() {
    let src = "#if (0) #debug \"no\" #if (1) #debug \"nested\" #end #elseif (1) #debug \"yes\" #else #debug \"no\" #end";
    assert_eq!(debug(src), "yes");
    assert_eq!(
        debug("#declare A=1; #ifdef (A) #debug \"a\" #end #ifndef (B) #debug \"b\" #end"),
        "ab"
    );
}

#[test]
fn switch_falls_through_without_retesting() {
    let src = "#switch (2) #case (1) #debug \"1\" #case (2) #debug \"2\" #case (3) #debug \"3\" #break #case (4) #debug \"4\" #end";
    assert_eq!(debug(src), "23");
    assert_eq!(
        debug("#switch (5) #range (1,5) #debug \"r\" #break #else #debug \"e\" #end"),
        "r"
    );
    assert_eq!(
        debug("#switch (9) #case (1) #debug \"1\" #else #debug \"e\" #end"),
        "e"
    );
}

#[test]
fn loops() {
    assert_eq!(
        debug("#declare I=0; #while (I<3) #debug str(I,0,0) #declare I=I+1; #end"),
        "012"
    );
    assert_eq!(
        debug("#for (I, 1, 3) #debug str(I,0,0) #end #debug str(I,0,0)"),
        "1234"
    );
    assert_eq!(debug("#for (I, 3, 1, -1) #debug str(I,0,0) #end"), "321");
    assert_eq!(
        debug("#for (I, 1, 9) #if (I=3) #break #end #debug str(I,0,0) #end"),
        "12"
    );
}

#[test]
fn endless_loop_times_out() {
    let opts = ParseOptions {
        parse_timeout: Some(std::time::Duration::from_millis(50)),
        ..Default::default()
    };
    let e = expand_str("t.pov", "#while (1) #end", &opts);
    assert!(e.diagnostics.last().unwrap().message.contains("timeout"));
}

#[test]
fn macros_return_tokens_and_recurse() {
    assert_eq!(eval("#macro Sq(X) (X*X) #end Sq(3)+1"), "10.0000000000");
    let fact = "#macro F(N) #if (N<=1) #local R=1; #else #local R=N*F(N-1); #end R #end";
    assert_eq!(eval(&format!("{fact} F(5)")), "120.0000000000");
}

#[test]
fn macro_arguments_by_reference_and_scoping() {
    let src = "#declare Q=1; #macro Inc(P) #declare P=P+1; #end Inc(Q) Inc(Q) #debug str(Q,0,0)";
    assert_eq!(debug(src), "3");
    let by_value = "#declare Q=1; #macro Inc(P) #declare P=P+1; #end Inc(Q+0) #debug str(Q,0,0)";
    assert_eq!(debug(by_value), "1");
    let scope = "#declare X=1; #macro M() #local X=2; #declare X=3; #declare G=5; #end M() #debug str(X+G,0,0)";
    assert_eq!(debug(scope), "6");
}

#[test]
fn macro_errors() {
    assert_eq!(
        error("#macro M(A,B) A #end M(1)"),
        "Expected 2 parameters but only 1 found."
    );
    assert!(error("#macro R(N) R(N+1) #end R(0)").contains("runaway recursion"));
    assert!(error("#macro M(A) A #end M(Undeclared)").contains("uninitialized identifier"));
}

#[test]
fn arrays() {
    let src = "#declare A = array[2][2] {{1,2},{3,4}}; #declare A[0][1] = 7; #debug str(A[0][1]+A[1][0],0,0) #debug str(dimension_size(A,1)+dimensions(A),0,0)";
    assert_eq!(debug(src), "104");
    assert!(error("#declare A = array[2]; #debug str(A[0],0,0)")
        .contains("uninitialized array element"));
    assert!(error("#declare A = array[2]; #declare A[2] = 1;").contains("out of range"));
}

#[test]
fn declaration_rules() {
    assert!(error("#declare A = 1 < 2;").contains("require semi-colon"));
    assert!(error("#declare x = 1;").contains("Expected 'undeclared identifier'"));
    assert_eq!(
        debug("#declare S = \"ab\"; #undef S #ifndef (S) #debug \"gone\" #end"),
        "gone"
    );
}

#[test]
fn unknown_identifier_gets_a_suggestion() {
    let e = run("#declare Radius = 1; #declare B = Radus;");
    let d = e.diagnostics.last().unwrap();
    assert_eq!(
        d.message,
        "Expected 'numeric expression', undeclared identifier 'Radus' found instead"
    );
    assert_eq!(d.help.as_deref(), Some("did you mean 'Radius'?"));
}

#[test]
fn error_directive_and_version() {
    assert_eq!(
        error("#error \"stop\""),
        "Parse halted by #error directive: stop"
    );
    assert_eq!(debug("#version 3.5; #debug str(version,0,2)"), "3.50");
}

#[test]
fn directives_inside_statements_pass_tokens_through() {
    let e = run("sphere { #if (1) 1 #else 2 #end }");
    let t: Vec<&str> = e.tokens.iter().map(|t| t.0.as_str()).collect();
    assert_eq!(t, ["kw sphere", "p {", "num 1", "p }"]);
}

#[test]
fn deep_recursion_through_declarations_stays_on_the_stack() {
    let count = "#macro F(N) #if (N<=0) #local R=0; #else #local R=1+F(N-1); #end R #end";
    let deepest = super::MAX_MACRO_DEPTH - 1;
    assert_eq!(
        debug(&format!("{count} #debug str(F({}),0,0)", deepest - 1)),
        format!("{}", deepest - 1)
    );
    assert!(error(&format!("{count} #declare A = F({});", deepest + 5)).contains("runaway"));
}

#[test]
fn nesting_limits_are_errors() {
    let deep = format!("#declare A = {}1{};", "(".repeat(5000), ")".repeat(5000));
    assert!(error(&deep).contains("nested too deeply"));
    let minus = format!("#declare A = {}1;", "-".repeat(5000));
    assert!(error(&minus).contains("nested too deeply"));
}

#[test]
fn file_output_is_restricted() {
    assert!(error("#fopen F \"/tmp/povrs_h1_forbidden.txt\" write").contains("only files below"));
    assert!(error("#fopen F \"../x.txt\" write").contains("only files below"));
}

#[test]
fn colours_are_single_precision_and_rgbt_drops_a_fifth_term() {
    assert_eq!(
        debug("#declare C = color red 1 transmit 0.3; #debug str(C.transmit,0,10)"),
        "0.3000000119"
    );
    assert_eq!(
        debug("#declare C = rgbt <1,2,3,4,5>; #debug vstr(5,C,\",\",0,0)"),
        "1,2,3,0,4"
    );
}

#[test]
fn user_functions() {
    let src = "#declare F = function(a, b) { a * 2 + (b < 1 ? 10 : 20) } #declare G = function { F(x, y) + max(z, 1, 2) + select(x, 1, 2) } #debug str(F(1, 0) + G(1, 5, 0), 0, 1)";
    assert_eq!(debug(src), "38.0");
    assert_eq!(
        eval("#declare H = function(u) { pow(u, 2) + pi * 0 } H(3)"),
        "9.0000000000"
    );
    assert!(
        error("#declare F = function(a) { a } #declare B = F(1, 2);")
            .contains("Expected 1 parameters")
    );
    assert!(run("#declare P = function { pattern { checker } }")
        .diagnostics
        .is_empty());
    let use_it = "#declare P = function { pattern { checker } } #declare A = P(1,2,3);";
    assert!(error(use_it).contains("needs the renderer's patterns"));
    let internal = "#declare S = function { internal(61) }";
    assert_eq!(eval(&format!("{internal} S(3, 4, 0, 1)")), "4.0000000000");
    assert!(error(&format!("{internal} #declare A = S(1, 2, 3);")).contains("Expected 4"));
    assert!(error("#declare S = function { internal(79) }").contains("Unknown internal"));
    let fact = "#declare F = function(C) { prod(i, 1, C, i) + sum(i, 1, C, i) }";
    assert_eq!(eval(&format!("{fact} F(4)")), "34.0000000000");
    // Functions are never redeclared, and nothing else becomes one (POV-Ray's rules).
    let twice = "#declare F = function { x } #declare F = 1;";
    assert!(error(twice).contains("Redeclaring functions is not allowed"));
    let onto = "#declare G = 1; #declare G = function { x }";
    assert_eq!(
        error(onto),
        "Attempted to redefine float identifier as function identifier."
    );
    let fresh = "#macro M() #local H = function { x } #end M() M() \
                 #declare K = function { x } #undef K #declare K = function { 2 }";
    assert_eq!(eval(&format!("{fresh} K(0, 0, 0)")), "2.0000000000");
    // A range too long to finish stops after ten million rounds.
    let long = "#declare L = function { sum(i, 0, 1e300, 1) }";
    assert_eq!(eval(&format!("{long} L(0, 0, 0)")), "10000000.0000000000");
    // Transform functions need the scene grammar, which expansion runs without.
    let nested = "#declare T = function { transform { translate x } } \
                  #declare U = function { T(x, y, z).x * 10 } #debug str(U(1, 0, 0), 0, 1)";
    let out = crate::parse_str("t.pov", nested, &ParseOptions::default());
    assert_eq!(out.debug_output, "20.0");
}

#[test]
fn lenient_forms_povray_accepts() {
    assert_eq!(
        debug("#declare V = < -1 2 3 >; #debug vstr(3, V, \",\", 0, 0)"),
        "-1,2,3"
    );
    // Without commas a minus is binary, as in POV-Ray: `<1 -1 3>` is `<0, 3>`.
    assert_eq!(
        debug("#declare V = <1 -1 3>; #debug vstr(2, V, \",\", 0, 0)"),
        "0,3"
    );
    assert_eq!(
        debug("#declare V = <1,2,3,>; #debug vstr(3, V, \",\", 0, 0)"),
        "1,2,3"
    );
    assert_eq!(
        debug("#declare M = 400; #if (0 < M < 360) #debug \"chained\" #end"),
        "chained"
    );
    assert_eq!(
        debug("#declare S = \"\"; #if (S != \"\") #debug \"x\" #else #debug \"empty\" #end"),
        "empty"
    );
    assert_eq!(
        debug("#declare deprecated once \"old\" T = 1; #debug str(T,0,0)"),
        "1"
    );
    let stray = run("a # }");
    assert_eq!(
        stray
            .tokens
            .iter()
            .map(|t| t.0.as_str())
            .collect::<Vec<_>>(),
        ["id a", "p }"]
    );
}

#[test]
fn a_directive_after_an_array_runs_after_the_declaration() {
    let src = "#declare D = array[2]\n#declare D[0] = 5; #debug str(D[0],0,0)";
    assert_eq!(debug(src), "5");
}

#[test]
fn arrays_of_strings_and_initialisers_without_commas() {
    let src =
        "#declare S = array[3] { \"a\" \"b\", \"c\" } #declare T = S; #debug concat(T[0], T[2])";
    assert_eq!(debug(src), "ac");
}

#[test]
fn a_local_whose_value_ends_a_macro_body_stays_in_the_caller() {
    let src = "#macro S() \"s\" #end #macro M() #local L = S(); #debug L #end M()";
    let e = run(src);
    assert_eq!(e.debug_output, "s");
    assert!(e.tokens.is_empty(), "{:?}", e.tokens);
}

#[test]
fn deeply_nested_string_functions_are_an_error() {
    let deep = format!("#debug {}\"x\"{}", "concat(".repeat(3000), ")".repeat(3000));
    assert!(error(&deep).contains("nested too deeply"));
}

#[test]
fn plus_mv_counts_as_a_version_setting() {
    use crate::source::SourceFile;
    let file = SourceFile::new("t.pov".into(), "t.pov".into(), String::new());
    let opts = ParseOptions {
        initial_version: Some(3.6),
        ..Default::default()
    };
    let p = super::Parser::new(opts, file);
    assert!(p.version_set() && p.language_version() == 3.6);
    let file = SourceFile::new("t.pov".into(), "t.pov".into(), String::new());
    assert!(!super::Parser::new(ParseOptions::default(), file).version_set());
}

#[test]
fn versions_above_3_7_are_refused() {
    assert_eq!(
        error("#version 3.71;"),
        "Your scene file requires POV-Ray version 3.71 or later!"
    );
    assert_eq!(debug("#version 3.7; #debug str(version, 0, 2)"), "3.70");
}

#[test]
fn spline_functions_are_called_like_splines() {
    let src = "#declare F = function { spline { linear_spline 0, <0,0>, 1, <2,4> } } #debug vstr(2, F(0.5), \",\", 0, 0)";
    assert_eq!(debug(src), "1,2");
}

#[test]
fn splines_inside_function_bodies() {
    let src = "#declare S = spline { linear_spline 0, <0,0>, 1, <2,4> } #declare F = function { S(x).y * 10 } #debug str(F(0.5, 0, 0), 0, 0)";
    assert_eq!(debug(src), "20");
}

#[test]
fn deprecated_identifiers_warn_on_use() {
    let warnings = |src: &str| -> Vec<(String, u32)> {
        let e = run(src);
        e.diagnostics
            .iter()
            .map(|d| (d.message.clone(), d.span.map_or(0, |s| s.start)))
            .collect()
    };
    let every = "#declare deprecated \"old\" T = 1; #declare A = T + T;";
    assert_eq!(
        warnings(every),
        vec![("old".to_string(), 46), ("old".to_string(), 50)]
    );
    let once = "#declare deprecated once \"old\" T = 1; #declare A = T + T;";
    assert_eq!(warnings(once), vec![("old".to_string(), 51)]);
}

#[test]
fn exponent_without_digits_belongs_to_the_number() {
    assert_eq!(eval("1e+ + 2e"), "3.0000000000");
    assert_eq!(eval("1.5e-1"), "0.1500000000");
}

#[test]
fn unfinished_directives_in_a_loop_end_with_an_error() {
    let msg = error("#while (1) #declare A = #end");
    assert!(msg.starts_with("Too deeply nested directives"), "{msg}");
}

#[test]
fn macro_calls_nested_in_arguments_end_with_an_error() {
    let deep = format!(
        "#macro M(A) A #end #declare A = {}1{};",
        "M(".repeat(1500),
        ")".repeat(1500)
    );
    assert_eq!(
        error(&deep),
        "Too deeply nested macro calls in macro arguments."
    );
    let fine = format!(
        "#macro M(A) A #end #debug str({}1{}, 0, 0)",
        "M(".repeat(200),
        ")".repeat(200)
    );
    assert_eq!(debug(&fine), "1");
}

#[test]
fn a_parameter_that_ends_a_macro_body_passes_by_value() {
    let src = "#macro M(A) A #end #macro N(B) B #end #declare X = N(M(1)); \
               #debug str(X, 0, 0) #debug str(M(M(M(2))), 0, 0)";
    assert_eq!(debug(src), "12");
}

/// A scene big enough to be streamed, with loops and a macro whose tokens straddle the
/// lexer's chunks, gives the results a small one does.
#[test]
fn streamed_files_replay_loops_and_macros() {
    let cond = "(I < 3) & (0".to_string() + &" + 1".repeat(20_000) + " > 0)";
    let body = "#declare S = S + 1;\n".repeat(6_000);
    let scene = format!(
        "#declare S = 0; #declare I = 0;\n#while ({cond})\n{body}#declare I = I + 1;\n#end\n\
         #macro M(A) A * 2 {filler} #end\n#for (J, 1, 2)\n{body}#end\n\
         #debug str(M(S), 0, 0)\n",
        filler = "+ 0 ".repeat(20_000)
    );
    let padded = format!("{scene}//{}\n", "x".repeat(super::body::STREAM_BYTES));
    assert_eq!(debug(&scene), "60000");
    assert_eq!(debug(&padded), "60000");
    let bad = format!("{padded}#declare X = 1.2.3;");
    assert!(error(&bad).contains("additional '.'"));
}
