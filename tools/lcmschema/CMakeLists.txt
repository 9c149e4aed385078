# stride_lcmschema: run-time parser of the .lcm files, lcm-gen fingerprints, generic decoder.
stride_add_library(NAME lcmschema)
target_compile_definitions(stride_lcmschema
                           PRIVATE STRIDE_LCMSCHEMA_DEFAULT_DIR="${STRIDE_LCM_SCHEMA_DIR}")
