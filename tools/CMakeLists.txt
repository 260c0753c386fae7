add_subdirectory(eval)
add_subdirectory(detector)
add_subdirectory(language)
