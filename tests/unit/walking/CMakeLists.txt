# The kid walking pipeline's composition (libs/walking).
stride_add_gtest(NAME test_walking SOURCES test_kid_walking.cpp DEPS stride_walking)
