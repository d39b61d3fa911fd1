# One static library per concern; stages and tests link the ones they need.
# Include paths are relative to lib/ ("core/error.hpp", "artifact/writer.hpp").
add_subdirectory(core)
add_subdirectory(artifact)
add_subdirectory(stage)
add_subdirectory(pipeline)
add_subdirectory(analysis)
add_subdirectory(dem)
add_subdirectory(prep)
add_subdirectory(equilibrium)
add_subdirectory(response)
add_subdirectory(formats)
add_subdirectory(report)
add_subdirectory(crosscheck)
