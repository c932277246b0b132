<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 QoS profiles of tweezers: one participant profile and one writer and one
  reader profile per topic role (runtime/role.hpp maps topics to roles).
  Loaded through FASTRTPS_DEFAULT_PROFILES_FILE or a node's qos option.
  Deadline periods are not set here: each node derives them from the configured
  camera rate and sets them on the entity at creation.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- Nodes composed in one process (tweezers-container, docs/design/composition.md):
       user data between their participants goes by intra-process delivery, in the
       writing thread, with no copy and no wake-up. Discovery and liveliness keep the
       transports: Fast DDS 2.9.1's intra-process builtin liveliness (WLP) between two
       participants of one process deadlocks, each writer's lock held while taking the
       other's reader's. Process-wide; it changes nothing for a node alone. -->
  <library_settings>
    <intraprocess_delivery>USER_DATA_ONLY</intraprocess_delivery>
  </library_settings>
  <profiles>
    <transport_descriptors>
      <!-- A 1280x1024 mono8 frame (1.31 MB) is larger than the default 512 KiB
           segment: the copy path needs room for a few frames in flight. -->
      <transport_descriptor>
        <transport_id>tweezers_shm</transport_id>
        <type>SHM</type>
        <segment_size>16777216</segment_size>
        <maxMessageSize>4194304</maxMessageSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>tweezers_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="tweezers_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>tweezers_shm</transport_id>
          <transport_id>tweezers_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>2</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- camera/frame: newest frame wins; zero copy by data-sharing on one host -->
    <data_writer profile_name="frames_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- camera/frame: newest frame wins; zero copy by data-sharing on one host -->
    <data_reader profile_name="frames_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- vision/features: only the latest features matter.
         Liveliness MANUAL_BY_PARTICIPANT (the tracker asserts it by writing, and while idle),
         not AUTOMATIC: Fast DDS 2.9 lets any participant's AUTOMATIC liveliness message
         assert every remote AUTOMATIC writer, whoever owns it (eProsima/Fast-DDS#4373,
         fixed by #4501 in 2.10.4/2.13, not in Debian 12's 2.9), so a killed tracker's
         writer stayed alive until its participant's 2 s lease instead of this 0.5 s one
         (tests/pipeline/test_tracker_kill.cpp). No other writer uses this kind, so only
         the tracker's own participant asserts it. -->
    <data_writer profile_name="features_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>MANUAL_BY_PARTICIPANT</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- vision/features: only the latest features matter; liveliness as the writer's -->
    <data_reader profile_name="features_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>MANUAL_BY_PARTICIPANT</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- hand/joint_state: 1 kHz, latest wins -->
    <data_writer profile_name="state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- hand/joint_state: 1 kHz, latest wins -->
    <data_reader profile_name="state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- hand/joint_command: latest command, repaired if lost; the receiver checks its age -->
    <data_writer profile_name="command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- hand/joint_command: latest command, repaired if lost; the receiver checks its age -->
    <data_reader profile_name="command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- servo/status, sim/ground_truth: every sample counts (trial outcomes) -->
    <data_writer profile_name="status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- servo/status, sim/ground_truth: every sample counts (trial outcomes) -->
    <data_reader profile_name="status_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- system/diagnostics: a late joiner sees each node's last report -->
    <data_writer profile_name="diagnostics_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- system/diagnostics: a late joiner sees each node's last report -->
    <data_reader profile_name="diagnostics_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- system/trial, hand/estop: latched events -->
    <data_writer profile_name="events_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- system/trial, hand/estop: latched events -->
    <data_reader profile_name="events_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
