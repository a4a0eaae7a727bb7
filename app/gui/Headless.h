#pragma once
// `graspbox --headless SCENARIO... [options]`: renders scenarios offscreen (no window, no Qt), and
// optionally compares every image with a baseline. Starts its own Xvfb when DISPLAY is not set.
// Usage and exit codes: docs/headless.md.

/// Entry point for the headless mode; argv[1] is "--headless". Returns the process exit code:
/// 0 success, 1 a bad scenario / missing file / failed render / image mismatch, 2 bad arguments,
/// 77 rendering impossible with --skip-without-display (and CI not "true").
int runHeadless(int argc, char** argv);
