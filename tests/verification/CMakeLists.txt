wetmix_test(test_verification_impact SOURCES test_impact.cpp LIBS wetmix_core LABELS verification)
wetmix_test(test_verification_mfix SOURCES test_mfix.cpp LIBS wetmix_core LABELS verification)
