# Strict YAML reading: located messages, ranges, unknown keys, the resolved-values record.
rotorsim_gtest(config_tests LABEL unit SOURCES test_config_node.cpp)
