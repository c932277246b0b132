<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS Security governance of tweezers (OMG DDS Security 1.1, Fast DDS 2.9's
  builtin.Access-Permissions). scripts/make_security.sh signs it with the permissions CA
  into governance.p7s; the signed copy is what the nodes load. See README.md beside it.

  - Only authenticated participants join (allow_unauthenticated_participants false) and
    each must hold a permissions document for the domain (enable_join_access_control).
  - Discovery and liveliness traffic is encrypted, so an eavesdropper learns neither the
    topics nor the endpoints.
  - rtps_protection_kind is NONE: protecting whole RTPS messages would count as security
    on every endpoint, and Fast DDS then turns data-sharing off for all of them, frames
    included (DataWriterImpl::check_datasharing_compatible).
  - camera/frame is access-controlled but not encrypted: 1.31 MB frames at 500-1000 Hz
    stay on data-sharing (zero copy), which Fast DDS allows only for endpoints whose
    payload and submessages are unprotected. Who may publish or read it is still decided
    by the permissions at discovery.
  - Every other topic (hand/joint_command, hand/joint_state, vision/features, status,
    diagnostics, events) is access-controlled and encrypted and authenticated (AES-GCM)
    per submessage, which covers the payload it carries. Payload protection on top
    (data_protection_kind ENCRYPT) would only matter through a relay that forwards
    submessages; there is none, and it doubles the cipher work
    (docs/design/security-model.md).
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
          <topic_expression>camera/frame</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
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
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
