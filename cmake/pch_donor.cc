// Translation unit of the targets that build the shared precompiled headers
// (cmake/SmcTargets.cmake); the headers come from target_precompile_headers.
