<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rotation_control</name>
  <version>0.1.0</version>
  <description>
    Physics-based control of rolling, flipping and tumbling for a Dynamixel humanoid:
    rotation indices, a ProxSuite whole-body QP, a ground contact supervisor, a flight planner,
    a semi-implicit LCP simulator and a Dynamixel hardware interface.
  </description>
  <maintainer email="dev@rotation-control.invalid">rotation_control developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>ament_python</buildtool_depend>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>

  <!-- Python dependencies, by rosdep key. -->
  <exec_depend>pinocchio</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-serial</exec_depend>
  <exec_depend>python3-mujoco-pip</exec_depend>
  <exec_depend>python3-proxsuite-pip</exec_depend>
  <exec_depend>python3-dynamixel-sdk-pip</exec_depend>
  <exec_depend>python3-imageio-pip</exec_depend>

  <!-- The linters the suite runs (test/test_flake8.py, test_pep257.py, test_mypy.py; the
       licence header check, test/test_copyright.py, needs nothing): PyPI's flake8, pydocstyle
       and mypy, settings in setup.cfg, rather than ament_flake8/ament_pep257/ament_copyright. -->
  <test_depend>python3-flake8</test_depend>
  <test_depend>python3-pydocstyle</test_depend>
  <test_depend>python3-mypy</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>launch_testing</test_depend>
  <test_depend>launch_testing_ros</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
