//! The front end never panics and every diagnostic's span lies inside the source.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(source) = std::str::from_utf8(data)
        && let Err(error) = seqasub::compile(source)
    {
        for d in error.diagnostics() {
            assert!(d.span().start <= d.span().end && d.span().end <= source.len());
            assert_ne!(d.code(), "seqasub::internal");
        }
        let _ = error.render(false);
    }
});
