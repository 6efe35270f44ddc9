//! povrs-render: turns a parsed [`lang::ast::Scene`] into a world with acceleration
//! structures, traces it the way POV-Ray 3.7 does, and writes the image. The `povrs`
//! command line lives in [`cli`].
