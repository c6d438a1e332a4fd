#!/usr/bin/env bash
# DDS Security material for a span, with openssl: a test CA, one identity per node role
# (section, motion, gust, recorder, monitor), and the governance and permissions documents signed
# by the CA.  Roles: sections read Motion and Gust and write Load and their SectionSummary; motion
# sources write Motion and Timing and read Load; the gust node writes Gust; the recorder reads
# Load; every one of these reads and writes Heartbeat; the monitor (windloads-monitor) reads the
# summaries, Heartbeat and Timing, and writes none.
# Use with config/dds/secure.xml: WINDLOADS_CERTS=DIR and WINDLOADS_ROLE=<role> per process
# (launch_scripts/span.sh --secure DIR does this).
#
# Usage: launch_scripts/make_certs.sh DIR [--ca-name NAME]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
dir=""
ca_name="windloads test CA"
while (($#)); do
  case "$1" in
    --ca-name) ca_name="$2"; shift 2 ;;
    -h|--help) windloads_help 11; exit 0 ;;
    -*) echo "make_certs.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) dir="$1"; shift ;;
  esac
done
[[ -n "$dir" ]] || { echo "make_certs.sh: name the output folder (see --help)" >&2; exit 2; }
command -v openssl >/dev/null || { DEBIAN_FRONTEND=noninteractive apt-get install -y -qq openssl >/dev/null; }
mkdir -p "$dir"
cd "$dir"
printf '[req]\ndistinguished_name = dn\n[dn]\n[v3_ca]\nbasicConstraints = critical,CA:TRUE\nkeyUsage = critical,keyCertSign,cRLSign,digitalSignature\n' >ca.cnf
openssl req -x509 -newkey rsa:2048 -nodes -keyout ca_key.pem -out ca_cert.pem -days 3650 \
  -subj "/C=NL/O=windloads/CN=$ca_name" -config ca.cnf -extensions v3_ca 2>/dev/null
roles="section motion gust recorder monitor"
for role in $roles; do
  openssl req -newkey rsa:2048 -nodes -keyout "${role}_key.pem" -out "$role.csr" -subj "/C=NL/O=windloads/CN=$role" 2>/dev/null
  openssl x509 -req -in "$role.csr" -CA ca_cert.pem -CAkey ca_key.pem -CAcreateserial -out "${role}_cert.pem" -days 3650 2>/dev/null
  rm -f "$role.csr"
done
cat >governance.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
grant() {  # role "published topics" "subscribed topics" (no published topics: no publish rule)
  echo "    <grant name=\"$1\"><subject_name>CN=$1,O=windloads,C=NL</subject_name>"
  echo "      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2040-01-01T00:00:00</not_after></validity>"
  echo "      <allow_rule><domains><id_range><min>0</min><max>230</max></id_range></domains>"
  if [[ -n "$2" ]]; then echo "        <publish><topics>$(for t in $2; do printf '<topic>%s</topic>' "$t"; done)</topics><partitions><partition>*</partition></partitions></publish>"; fi
  echo "        <subscribe><topics>$(for t in $3; do printf '<topic>%s</topic>' "$t"; done)</topics><partitions><partition>*</partition></partitions></subscribe>"
  echo "      </allow_rule><default>DENY</default></grant>"
}
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd"><permissions>'
  # The *_batch topics: sections sharing a process (MotionBatch in, LoadBatch out).
  grant section "windloads_load windloads_load_batch windloads_summary windloads_heartbeat" "windloads_motion windloads_motion_batch windloads_gust windloads_heartbeat"
  grant motion "windloads_motion windloads_motion_batch windloads_timing windloads_heartbeat" "windloads_load windloads_load_batch windloads_heartbeat"
  grant gust "windloads_gust windloads_heartbeat" "windloads_motion windloads_motion_batch windloads_heartbeat"
  grant recorder "windloads_heartbeat" "windloads_load windloads_load_batch windloads_heartbeat"
  grant monitor "" "windloads_summary windloads_heartbeat windloads_timing"
  echo '</permissions></dds>'
} >permissions.xml
openssl smime -sign -in governance.xml -text -out governance.p7s -signer ca_cert.pem -inkey ca_key.pem
openssl smime -sign -in permissions.xml -text -out permissions.p7s -signer ca_cert.pem -inkey ca_key.pem
echo "make_certs.sh: CA, identities ($roles), signed governance and permissions in $dir"
