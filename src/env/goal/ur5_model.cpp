// UR5Reacher's MJCF, written for finerl from the kinematic and inertial facts of the HAC UR5 model (martius-lab/
// HiTS `hac_envs`, ur5.xml): bodies, frames, inertials, joints, options, default class and actuators as there.
// The collision meshes are replaced by primitives fitted to their bounding boxes in the body frames: base
// x +-0.074, y [-0.11, 0.074], z [-0.003, 0.021] (a box); shoulder +-0.06 (a sphere r 0.06); upper arm
// x, y +-0.06, z [-0.06, 0.485] (a capsule r 0.06 from z 0 to 0.425); forearm x, y +-0.058, z [-0.058, 0.431]
// (a capsule r 0.058 from z 0 to 0.373). The top-level default class is named "all", as in the reference, so the
// floor gets its contact parameters too. The wrist site (0, 0, 0.39225 in the forearm frame, where the
// reference's removed wrist body sat) marks the point whose height the goal rule checks. The mocap marker bodies
// (pictures only) come after the arm, so the arm's body ids are 1-4.
#include "finerl/env/goal/ur5_reacher.hpp"

namespace finerl::goal {

const char* ur5_reacher_mjcf() {
  return R"(<mujoco model="ur5_reacher">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="Euler" gravity="0 0 -9.81" impratio="5" tolerance="1e-10" cone="elliptic"/>
  <size njmax="550" nconmax="150"/>
  <default class="all">
    <joint damping="1"/>
    <geom condim="4" solref="0.01 1" solimp="0.99 0.99 0.01" rgba="0.7 0.7 0.75 1"/>
  </default>
  <worldbody>
    <light name="light1" pos="0 -0.25 3" dir="0 0 -1" directional="true"/>
    <light name="light2" pos="0 0.25 3" dir="0 0 -1" directional="true"/>
    <camera name="track" pos="0 1.5 1" xyaxes="-1 0 0 0 -0.55 0.83"/>
    <geom name="bottom_plane" type="plane" size="5 5 0.1" rgba="0.45 0.5 0.45 1"/>
    <body name="base_link" childclass="all" pos="0 0 0">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="4" diaginertia="0.0072 0.00443333 0.00443333"/>
      <geom name="c_base_link" type="box" pos="0 -0.018 0.009" size="0.074 0.092 0.012"/>
      <body name="shoulder_link" pos="0 0 0.089159">
        <inertial pos="0 0 0" mass="3.7" diaginertia="0.0102675 0.0102675 0.00666"/>
        <joint name="shoulder_pan_joint" pos="0 0 0" axis="0 0 1" damping="10"/>
        <geom name="c_shoulder_link" type="sphere" size="0.06"/>
        <body name="upper_arm_link" pos="0 0.13585 0" quat="0.707107 0 0.707107 0">
          <inertial pos="0 0 0.28" mass="8.393" diaginertia="0.226891 0.226891 0.0151074"/>
          <joint name="shoulder_lift_joint" pos="0 0 0" axis="0 1 0" damping="10"/>
          <geom name="c_upper_arm_link" type="capsule" fromto="0 0 0 0 0 0.425" size="0.06"/>
          <body name="forearm_link" pos="0 -0.1197 0.425">
            <inertial pos="0 0 0.25" mass="2.275" diaginertia="0.0494433 0.0494433 0.004095"/>
            <joint name="elbow_joint" pos="0 0 0" axis="0 1 0" damping="10"/>
            <geom name="c_forearm_link" type="capsule" fromto="0 0 0 0 0 0.373" size="0.058"/>
            <site name="wrist" pos="0 0 0.39225" size="0.02"/>
          </body>
        </body>
      </body>
    </body>
    <!-- Markers for pictures only (mocap bodies with sites: no mass, no contacts): the desired goal's elbow and wrist
         (yellow, as in the reference) and those of up to three subgoals (magenta). -->
    <body name="goal_elbow" mocap="true"><site type="box" size="0.04 0.04 0.04" rgba="1 1 0 0.5"/></body>
    <body name="goal_wrist" mocap="true"><site type="box" size="0.04 0.04 0.04" rgba="1 1 0 0.5"/></body>
    <body name="subgoal_0_elbow" mocap="true"><site type="box" size="0.03 0.03 0.03" rgba="1 0 1 0"/></body>
    <body name="subgoal_0_wrist" mocap="true"><site type="box" size="0.03 0.03 0.03" rgba="1 0 1 0"/></body>
    <body name="subgoal_1_elbow" mocap="true"><site type="box" size="0.03 0.03 0.03" rgba="1 0 1 0"/></body>
    <body name="subgoal_1_wrist" mocap="true"><site type="box" size="0.03 0.03 0.03" rgba="1 0 1 0"/></body>
    <body name="subgoal_2_elbow" mocap="true"><site type="box" size="0.03 0.03 0.03" rgba="1 0 1 0"/></body>
    <body name="subgoal_2_wrist" mocap="true"><site type="box" size="0.03 0.03 0.03" rgba="1 0 1 0"/></body>
  </worldbody>
  <actuator>
    <general name="shoulder_pan_joint" joint="shoulder_pan_joint" ctrllimited="true" forcelimited="true"
             ctrlrange="-3.15 3.15" forcerange="-150 150" biastype="affine" gainprm="10 0 0" biasprm="0 0 -10"/>
    <general name="shoulder_lift_joint" joint="shoulder_lift_joint" ctrllimited="true" forcelimited="true"
             ctrlrange="-5.0 5.0" forcerange="-150 150" biastype="affine" gainprm="10 0 0" biasprm="0 0 -10"/>
    <general name="elbow_joint" joint="elbow_joint" ctrllimited="true" forcelimited="true"
             ctrlrange="-3.15 3.15" forcerange="-150 150" biastype="affine" gainprm="10 0 0" biasprm="0 0 -10"/>
  </actuator>
</mujoco>
)";
}

}  // namespace finerl::goal
