// The one source of each precompiled-header target (cmake/ttr_build_speed.cmake).
