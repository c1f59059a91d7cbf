# Scan, trajectory and mesh files. PCL is used only inside io/*.cpp (PCD reading); the public
# io headers do not include it, so modules that include them do not compile PCL.
lidarmesh_module(io DEPENDS lidarmesh_core ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
target_include_directories(lidarmesh_io SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})

# ROS 1 bags (bag_source, bag_writer): Debian's librosbag-storage-dev (rosbag::Bag, View) and
# libsensor-msgs-dev (PointCloud2), found here by hand, because their catkin CMake configs
# pull in ament_cmake, which needs Python's ament_package. rosbag/bag.h includes pluginlib,
# which includes class_loader, rcpputils, rcutils and ament_index_cpp, each under its own
# include/<name>/ folder. Only bag_*.cpp and io/detail/point_cloud2.hpp include ROS headers;
# the include folders are public so that tests can write unusual bags themselves.
set(ros_include_dirs "")
foreach(header rosbag/bag.h sensor_msgs/PointCloud2.h ros/serialization.h)
  string(MAKE_C_IDENTIFIER ${header} var)
  find_path(LIDARMESH_ROS_${var} ${header})
  if(NOT LIDARMESH_ROS_${var})
    message(FATAL_ERROR "${header} not found: install librosbag-storage-dev, "
      "libsensor-msgs-dev and libroscpp-core-dev (scripts/install_deps.sh)")
  endif()
endforeach()
foreach(dep pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(NOT EXISTS /usr/include/${dep}/${dep})
    message(FATAL_ERROR "/usr/include/${dep}/${dep} not found: install librosbag-storage-dev "
      "(scripts/install_deps.sh)")
  endif()
  list(APPEND ros_include_dirs /usr/include/${dep})
endforeach()
set(ros_libraries "")
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(LIDARMESH_ROS_LIB_${lib} ${lib})
  if(NOT LIDARMESH_ROS_LIB_${lib})
    message(FATAL_ERROR "lib${lib}.so not found: install librosbag-storage-dev and "
      "libroscpp-core-dev (scripts/install_deps.sh)")
  endif()
  list(APPEND ros_libraries ${LIDARMESH_ROS_LIB_${lib}})
endforeach()
target_include_directories(lidarmesh_io SYSTEM PUBLIC ${ros_include_dirs})
target_link_libraries(lidarmesh_io PUBLIC ${ros_libraries})
