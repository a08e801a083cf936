# Human motion predictors: constant velocity, linear, oracle, Social GAN.
# Social GAN (and its trainer) need libtorch, which is a private dependency
# included by social_gan.cc and sgan_trainer.cc only.
set(MPTEB_PREDICTORS_SOURCES
  constant_velocity_predictor.cc
  evaluation.cc
  json_reader.cc
  linear_predictor.cc
  oracle_predictor.cc
  predictor.cc
  predictor_factory.cc
  sgan_model_file.cc
  trajectory_dataset.cc
)
set(MPTEB_PREDICTORS_HEADERS
  constant_velocity_predictor.h
  evaluation.h
  json_reader.h
  linear_predictor.h
  oracle_predictor.h
  predictor.h
  predictor_factory.h
  sgan_model_file.h
  sgan_trainer.h
  social_gan_predictor.h
  trajectory_dataset.h
)
set(MPTEB_PREDICTORS_PRIVATE_DEPS TBB::tbb)
if(MPTEB_WITH_TORCH)
  list(APPEND MPTEB_PREDICTORS_SOURCES social_gan.cc sgan_trainer.cc)
  list(APPEND MPTEB_PREDICTORS_PRIVATE_DEPS ${TORCH_LIBRARIES})
  # libtorch calls sgemm_ through libblas.so.3 (update-alternatives: OpenBLAS
  # when installed). Debian's Ceres puts ATLAS's libf77blas.so.3 into every
  # executable's direct dependencies, which then wins the symbol lookup over
  # libtorch's libblas.so.3, so torch ran on ATLAS whatever the alternative
  # said (training 1.6 s/iter instead of 0.94). Naming libblas.so.3 here, kept
  # despite the --as-needed that TorchConfig leaves on, puts it ahead.
  find_library(MPTEB_BLAS3_LIBRARY NAMES libblas.so.3)
  if(MPTEB_BLAS3_LIBRARY AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
    list(APPEND MPTEB_PREDICTORS_PRIVATE_DEPS
      "-Wl,--push-state,--no-as-needed,${MPTEB_BLAS3_LIBRARY},--pop-state")
  endif()
endif()

mpteb_add_library(predictors
  SOURCES ${MPTEB_PREDICTORS_SOURCES}
  HEADERS ${MPTEB_PREDICTORS_HEADERS}
  PUBLIC_DEPS mpteb::framework Eigen3::Eigen glog::glog
  PRIVATE_DEPS ${MPTEB_PREDICTORS_PRIVATE_DEPS}
)
# Where data/eth_ucy is found by default.
target_compile_definitions(mpteb_predictors PRIVATE
  MPTEB_PREDICTORS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(MPTEB_WITH_TORCH)
  target_compile_definitions(mpteb_predictors PUBLIC MPTEB_HAVE_TORCH)
endif()
