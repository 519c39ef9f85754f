# One library per layer; dependencies point down only (docs/design.md "Layers").
add_subdirectory(check)  # header-only parameter checks, below every layer
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(runtime)
add_subdirectory(experiment)
add_subdirectory(cli)
