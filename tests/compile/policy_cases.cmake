# Must-not-compile cases for policy types (included from CMakeLists.txt).
# Granular hydrodynamics: a d = 1 (rods) transport model is refused (physics.md 3.6).
shaken_must_not_compile(hydro_rods_model "d = 1 \\(rods\\) continuum transport model is refused")
