# Every dependency comes from the system (Debian packages; scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

if(MINAV_BUILD_SIMULATOR)
  # Bullet in double precision (Debian ships both builds; the -float64 libraries need
  # BT_USE_DOUBLE_PRECISION on every translation unit that includes Bullet headers).
  find_package(Bullet REQUIRED CONFIG)
  if(NOT TARGET minav_bullet)
    add_library(minav_bullet INTERFACE IMPORTED)
    set(_minav_bullet_libs)
    foreach(_lib BulletDynamics BulletCollision LinearMath)
      find_library(MINAV_${_lib}_LIBRARY NAMES ${_lib}-float64 REQUIRED)
      list(APPEND _minav_bullet_libs ${MINAV_${_lib}_LIBRARY})
    endforeach()
    find_path(MINAV_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
    set_target_properties(minav_bullet PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${MINAV_BULLET_INCLUDE_DIR}"
      INTERFACE_COMPILE_DEFINITIONS "BT_USE_DOUBLE_PRECISION"
      INTERFACE_LINK_LIBRARIES "${_minav_bullet_libs}")
  endif()
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  find_package(assimp REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
endif()

if(MINAV_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MINAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
