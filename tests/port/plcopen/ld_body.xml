<?xml version='1.0' encoding='utf-8'?>
<project xmlns:ns1="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-10-02T11:30:12"/>
  <contentHeader name="Unnamed" modificationDateTime="2024-10-02T11:41:09">
    <coordinateInfo>
      <fbd>
        <scaling x="10" y="10"/>
      </fbd>
      <ld>
        <scaling x="10" y="10"/>
      </ld>
      <sfc>
        <scaling x="10" y="10"/>
      </sfc>
    </coordinateInfo>
  </contentHeader>
  <types>
    <dataTypes/>
    <pous>
      <pou name="program0" pouType="program">
        <interface>
          <localVars>
            <variable name="start" address="%IX0.0">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="stop" address="%IX0.1">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="motor" address="%QX0.0">
              <type>
                <BOOL/>
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <LD>
            <leftPowerRail localId="1" height="80" width="10">
              <position x="80" y="60"/>
              <connectionPointOut formalParameter="">
                <relPosition x="10" y="20"/>
              </connectionPointOut>
              <connectionPointOut formalParameter="">
                <relPosition x="10" y="60"/>
              </connectionPointOut>
            </leftPowerRail>
            <contact localId="2" height="20" width="30" negated="false">
              <position x="150" y="70"/>
              <connectionPointIn>
                <relPosition x="0" y="10"/>
                <connection refLocalId="1">
                  <position x="150" y="80"/>
                  <position x="90" y="80"/>
                </connection>
              </connectionPointIn>
              <connectionPointOut>
                <relPosition x="30" y="10"/>
              </connectionPointOut>
              <variable>start</variable>
            </contact>
            <contact localId="3" height="20" width="30" negated="false">
              <position x="150" y="110"/>
              <connectionPointIn>
                <relPosition x="0" y="10"/>
                <connection refLocalId="1">
                  <position x="150" y="120"/>
                  <position x="90" y="120"/>
                </connection>
              </connectionPointIn>
              <connectionPointOut>
                <relPosition x="30" y="10"/>
              </connectionPointOut>
              <variable>motor</variable>
            </contact>
            <contact localId="4" height="20" width="30" negated="true">
              <position x="260" y="70"/>
              <connectionPointIn>
                <relPosition x="0" y="10"/>
                <connection refLocalId="2">
                  <position x="260" y="80"/>
                  <position x="180" y="80"/>
                </connection>
                <connection refLocalId="3">
                  <position x="260" y="80"/>
                  <position x="220" y="80"/>
                  <position x="220" y="120"/>
                  <position x="180" y="120"/>
                </connection>
              </connectionPointIn>
              <connectionPointOut>
                <relPosition x="30" y="10"/>
              </connectionPointOut>
              <variable>stop</variable>
            </contact>
            <coil localId="5" height="20" width="30" negated="false">
              <position x="400" y="70"/>
              <connectionPointIn>
                <relPosition x="0" y="10"/>
                <connection refLocalId="4">
                  <position x="400" y="80"/>
                  <position x="290" y="80"/>
                </connection>
              </connectionPointIn>
              <connectionPointOut>
                <relPosition x="30" y="10"/>
              </connectionPointOut>
              <variable>motor</variable>
            </coil>
            <rightPowerRail localId="6" height="80" width="10">
              <position x="500" y="60"/>
              <connectionPointIn>
                <relPosition x="0" y="20"/>
                <connection refLocalId="5">
                  <position x="500" y="80"/>
                  <position x="430" y="80"/>
                </connection>
              </connectionPointIn>
              <connectionPointIn>
                <relPosition x="0" y="60"/>
              </connectionPointIn>
            </rightPowerRail>
          </LD>
        </body>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations>
      <configuration name="Config0">
        <resource name="Res0">
          <task name="task0" priority="0" interval="T#20ms">
            <pouInstance name="instance0" typeName="program0"/>
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
</project>
