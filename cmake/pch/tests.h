// protos.h plus GoogleTest: the precompiled header of the test executables.
#include "protos.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
