<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later
     File types BrakeLab opens on a double-click (docs/packaging.md, "File types"). Only formats
     with their own extension or signature get a type; generic extensions (.csv, .txt, .log,
     .bin, .dat) stay with the types the desktop already has for them. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-brakelab-session">
    <comment>BrakeLab session</comment>
    <comment xml:lang="zh_CN">BrakeLab 检验会话</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.brakelab"/>
    <magic priority="60">
      <match type="string" value="&quot;brakelab-session&quot;" offset="0:128"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-ubx">
    <comment>u-blox UBX receiver log</comment>
    <comment xml:lang="zh_CN">u-blox UBX 接收机记录</comment>
    <acronym>UBX</acronym>
    <expanded-acronym>u-blox binary protocol</expanded-acronym>
    <glob pattern="*.ubx"/>
    <magic priority="40">
      <match type="string" value="\xb5\x62" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="text/x-nmea">
    <comment>NMEA 0183 receiver log</comment>
    <comment xml:lang="zh_CN">NMEA 0183 接收机记录</comment>
    <acronym>NMEA</acronym>
    <expanded-acronym>National Marine Electronics Association</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.nmea"/>
  </mime-type>
  <mime-type type="text/x-vbo">
    <comment>Racelogic VBOX log</comment>
    <comment xml:lang="zh_CN">Racelogic VBOX 记录</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.vbo"/>
    <magic priority="50">
      <match type="string" value="File created on" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-vbb">
    <comment>Racelogic VBOX binary log</comment>
    <comment xml:lang="zh_CN">Racelogic VBOX 二进制记录</comment>
    <glob pattern="*.vbb"/>
    <magic priority="50">
      <match type="string" value="VBB" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-sbf">
    <comment>Septentrio SBF log</comment>
    <comment xml:lang="zh_CN">Septentrio SBF 记录</comment>
    <glob pattern="*.sbf"/>
  </mime-type>
</mime-info>
