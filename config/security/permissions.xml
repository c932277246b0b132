<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS Security permissions of tweezers: one grant per identity, its subject the subject of
  the certificate scripts/make_security.sh makes for it (RFC 2253 order: CN first, as
  Fast DDS 2.9 compares them in order). Default DENY: a topic not listed is refused.
  Only servo publishes hand/joint_command; only sim and hw_bridge publish hand/joint_state.
  The script signs this file with the permissions CA into permissions.p7s.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <!-- the simulator: stands in for the camera, the frame grabber, the bridge and the hand -->
    <grant name="sim">
      <subject_name>CN=sim,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>camera/frame</topic>
          <topic>hand/joint_state</topic>
          <topic>sim/ground_truth</topic>
          <topic>system/diagnostics</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>hand/joint_command</topic>
          <topic>servo/status</topic>
          <topic>system/trial</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- the camera PC's frame source -->
    <grant name="frame_grabber">
      <subject_name>CN=frame_grabber,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>camera/frame</topic>
          <topic>system/diagnostics</topic>
        </topics></publish>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- features from frames -->
    <grant name="tracker">
      <subject_name>CN=tracker,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>vision/features</topic>
          <topic>system/diagnostics</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>camera/frame</topic>
          <topic>system/trial</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- the only publisher of hand/joint_command -->
    <grant name="servo">
      <subject_name>CN=servo,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>hand/joint_command</topic>
          <topic>servo/status</topic>
          <topic>system/diagnostics</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>vision/features</topic>
          <topic>hand/joint_state</topic>
          <topic>system/trial</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- the real hand: applies commands, publishes the joint state -->
    <grant name="hw_bridge">
      <subject_name>CN=hw_bridge,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>hand/joint_state</topic>
          <topic>system/diagnostics</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>hand/joint_command</topic>
          <topic>hand/estop</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- reads what it reports on; publishes only its own diagnostics -->
    <grant name="monitor">
      <subject_name>CN=monitor,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>system/diagnostics</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>camera/frame</topic>
          <topic>vision/features</topic>
          <topic>hand/joint_command</topic>
          <topic>hand/joint_state</topic>
          <topic>servo/status</topic>
          <topic>sim/ground_truth</topic>
          <topic>system/diagnostics</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- the trial runner: starts trials, reads outcomes -->
    <grant name="trials">
      <subject_name>CN=trials,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>system/trial</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>system/diagnostics</topic>
          <topic>vision/features</topic>
          <topic>hand/joint_state</topic>
          <topic>servo/status</topic>
          <topic>sim/ground_truth</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- an operator console: emergency stop and trial control -->
    <grant name="operator">
      <subject_name>CN=operator,O=tweezers</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>
          <topic>hand/estop</topic>
          <topic>system/trial</topic>
        </topics></publish>
        <subscribe><topics>
          <topic>system/diagnostics</topic>
          <topic>servo/status</topic>
        </topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
