set(MPTEB_PREDICTORS_TEST_SOURCES
  predictor_test.cc
  trajectory_dataset_test.cc
  evaluation_test.cc
  sgan_model_file_test.cc
  json_reader_test.cc
)
if(MPTEB_WITH_TORCH)
  # These test files use only the plain headers (no torch includes); they
  # are guarded by MPTEB_HAVE_TORCH as well.
  list(APPEND MPTEB_PREDICTORS_TEST_SOURCES
    social_gan_predictor_test.cc
    sgan_trainer_test.cc
  )
endif()
mpteb_add_test(predictors_test
  SOURCES ${MPTEB_PREDICTORS_TEST_SOURCES}
  DEPS mpteb::predictors
)
