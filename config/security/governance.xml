<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS Security governance of tweezers (OMG DDS Security 1.1, Fast DDS 2.9's
  builtin.Access-Permissions). scripts/make_security.sh signs it with the permissions CA
  into governance.p7s; the signed copy is what the nodes load. README.md beside it has
  the threat model and the reasons; in short:

  - Only authenticated participants join (allow_unauthenticated_participants false) and
    each must hold a permissions document for the domain (enable_join_access_control).
  - Discovery and liveliness traffic is encrypted, so an eavesdropper learns neither the
    topics nor the endpoints.
  - rtps_protection_kind NONE: protecting whole RTPS messages counts as security on every
    endpoint, and Fast DDS then turns data-sharing off for all of them, frames included
    (RTPSParticipantImpl::is_security_enabled_for_writer).
  - Every topic is access-controlled for reading and writing (permissions.xml), and its
    discovery and liveliness are protected. The first rule whose expression matches a
    topic decides its protection:
    - hand/joint_command, hand/estop, hand/joint_state: what moves the hand and what it
      is told the hand does. Encrypted and authenticated (AES-GCM) per submessage, which
      covers the payload inside and the reliable writers' heartbeats and acknowledgements.
    - camera/frame: unprotected submessages and payload, so Fast DDS keeps data-sharing
      (zero copy) for it; frames never leave the camera PC.
    - everything else (vision/features, servo/status, sim/ground_truth, system/trial,
      system/diagnostics): signed (AES-GMAC) per submessage: integrity and origin within
      the cell, no secrecy, as none of it tells more than the frames it comes from.
  - data_protection_kind NONE everywhere: payload protection on top of the submessage's
    only matters through a relay that forwards submessages; there is none.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>hand/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <topic_expression>camera/frame</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
