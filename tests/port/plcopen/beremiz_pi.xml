<?xml version='1.0' encoding='utf-8'?>
<project xmlns:ns1="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-11-04T09:12:40"/>
  <contentHeader name="PI test" modificationDateTime="2024-11-04T10:03:17">
    <coordinateInfo>
      <fbd>
        <scaling x="8" y="8"/>
      </fbd>
      <ld>
        <scaling x="0" y="0"/>
      </ld>
      <sfc>
        <scaling x="0" y="0"/>
      </sfc>
    </coordinateInfo>
  </contentHeader>
  <types>
    <dataTypes/>
    <pous>
      <pou name="program0" pouType="program">
        <interface>
          <inputVars>
            <variable name="sp">
              <type>
                <REAL/>
              </type>
            </variable>
            <variable name="pv">
              <type>
                <REAL/>
              </type>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="u">
              <type>
                <REAL/>
              </type>
            </variable>
          </outputVars>
          <localVars>
            <variable name="kp">
              <type>
                <REAL/>
              </type>
              <initialValue>
                <simpleValue value="0.5"/>
              </initialValue>
            </variable>
            <variable name="ki_dt">
              <type>
                <REAL/>
              </type>
              <initialValue>
                <simpleValue value="0.01"/>
              </initialValue>
            </variable>
            <variable name="acc">
              <type>
                <REAL/>
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <FBD>
            <block localId="14" typeName="LIMIT" executionOrderId="0" height="80" width="72">
              <position x="704" y="88"/>
              <inputVariables>
                <variable formalParameter="MN">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="12">
                      <position x="704" y="118"/>
                      <position x="688" y="118"/>
                      <position x="688" y="78"/>
                      <position x="672" y="78"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="11" formalParameter="OUT">
                      <position x="704" y="138"/>
                      <position x="664" y="138"/>
                      <position x="664" y="118"/>
                      <position x="624" y="118"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="MX">
                  <connectionPointIn>
                    <relPosition x="0" y="70"/>
                    <connection refLocalId="13">
                      <position x="704" y="158"/>
                      <position x="688" y="158"/>
                      <position x="688" y="198"/>
                      <position x="672" y="198"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="72" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <outVariable localId="15" executionOrderId="0" height="30" width="32" negated="false">
              <position x="832" y="103"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="14" formalParameter="OUT">
                  <position x="832" y="118"/>
                  <position x="776" y="118"/>
                </connection>
              </connectionPointIn>
              <expression>u</expression>
            </outVariable>
            <block localId="3" typeName="SUB" executionOrderId="0" height="60" width="64">
              <position x="144" y="88"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="1">
                      <position x="144" y="118"/>
                      <position x="80" y="118"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="2">
                      <position x="144" y="138"/>
                      <position x="112" y="138"/>
                      <position x="112" y="158"/>
                      <position x="80" y="158"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="1" executionOrderId="0" height="30" width="32" negated="false">
              <position x="48" y="103"/>
              <connectionPointOut>
                <relPosition x="32" y="15"/>
              </connectionPointOut>
              <expression>sp</expression>
            </inVariable>
            <inVariable localId="2" executionOrderId="0" height="30" width="32" negated="false">
              <position x="48" y="143"/>
              <connectionPointOut>
                <relPosition x="32" y="15"/>
              </connectionPointOut>
              <expression>pv</expression>
            </inVariable>
            <block localId="9" typeName="ADD" executionOrderId="0" height="60" width="64">
              <position x="448" y="328"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="8">
                      <position x="448" y="358"/>
                      <position x="368" y="358"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="7" formalParameter="OUT">
                      <position x="448" y="378"/>
                      <position x="408" y="378"/>
                      <position x="408" y="262"/>
                      <position x="368" y="262"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="8" executionOrderId="0" height="30" width="48" negated="false">
              <position x="320" y="343"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>acc</expression>
            </inVariable>
            <outVariable localId="10" executionOrderId="0" height="30" width="48" negated="false">
              <position x="600" y="343"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="9" formalParameter="OUT">
                  <position x="600" y="358"/>
                  <position x="512" y="358"/>
                </connection>
              </connectionPointIn>
              <expression>acc</expression>
            </outVariable>
            <block localId="5" typeName="MUL" executionOrderId="0" height="60" width="64">
              <position x="304" y="88"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="3" formalParameter="OUT">
                      <position x="304" y="118"/>
                      <position x="208" y="118"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="4">
                      <position x="304" y="138"/>
                      <position x="272" y="138"/>
                      <position x="272" y="158"/>
                      <position x="240" y="158"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="4" executionOrderId="0" height="30" width="32" negated="false">
              <position x="208" y="143"/>
              <connectionPointOut>
                <relPosition x="32" y="15"/>
              </connectionPointOut>
              <expression>kp</expression>
            </inVariable>
            <block localId="7" typeName="MUL" executionOrderId="0" height="60" width="64">
              <position x="304" y="232"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="3" formalParameter="OUT">
                      <position x="304" y="262"/>
                      <position x="256" y="262"/>
                      <position x="256" y="118"/>
                      <position x="208" y="118"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="6">
                      <position x="304" y="282"/>
                      <position x="276" y="282"/>
                      <position x="276" y="302"/>
                      <position x="248" y="302"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="6" executionOrderId="0" height="30" width="56" negated="false">
              <position x="192" y="287"/>
              <connectionPointOut>
                <relPosition x="56" y="15"/>
              </connectionPointOut>
              <expression>ki_dt</expression>
            </inVariable>
            <block localId="11" typeName="ADD" executionOrderId="0" height="60" width="64">
              <position x="560" y="88"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="5" formalParameter="OUT">
                      <position x="560" y="118"/>
                      <position x="368" y="118"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="9" formalParameter="OUT">
                      <position x="560" y="138"/>
                      <position x="536" y="138"/>
                      <position x="536" y="358"/>
                      <position x="512" y="358"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="12" executionOrderId="0" height="30" width="56" negated="false">
              <position x="616" y="63"/>
              <connectionPointOut>
                <relPosition x="56" y="15"/>
              </connectionPointOut>
              <expression>-10.0</expression>
            </inVariable>
            <inVariable localId="13" executionOrderId="0" height="30" width="56" negated="false">
              <position x="616" y="183"/>
              <connectionPointOut>
                <relPosition x="56" y="15"/>
              </connectionPointOut>
              <expression>10.0</expression>
            </inVariable>
            <comment localId="16" height="60" width="520">
              <position x="48" y="400"/>
              <content>
                <xhtml:p><![CDATA[PI controller: u := LIMIT(-10.0, kp*(sp-pv) + acc, 10.0)
acc := acc + ki_dt*(sp-pv), the integral kept in a local variable]]></xhtml:p>
              </content>
            </comment>
          </FBD>
        </body>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations>
      <configuration name="config">
        <resource name="resource1">
          <task name="task0" priority="0" interval="T#10ms">
            <pouInstance name="instance0" typeName="program0"/>
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
</project>
