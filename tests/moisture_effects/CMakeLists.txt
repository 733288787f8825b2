wetmix_test(test_moisture_effects_dynamics SOURCES bridge_dynamics_test.cpp LIBS wetmix_core
            LABELS moisture_effects verification)
wetmix_test(test_moisture_effects_config SOURCES bridge_config_test.cpp LIBS wetmix_core
            LABELS moisture_effects unit)
