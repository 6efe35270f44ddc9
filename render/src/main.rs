fn main() {
    std::process::exit(render::cli::main());
}
