add_subdirectory(eval)
add_subdirectory(grounding)
add_subdirectory(detector)
add_subdirectory(language)
