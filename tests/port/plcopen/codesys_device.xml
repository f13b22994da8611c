<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0200">
  <fileHeader companyName="" productName="CODESYS" productVersion="CODESYS V3.5 SP14 Patch 3" creationDateTime="2024-06-11T15:22:08.5129073" />
  <contentHeader name="Scaling.project" modificationDateTime="2024-06-11T15:19:44.8871530">
    <coordinateInfo>
      <fbd>
        <scaling x="1" y="1" />
      </fbd>
      <ld>
        <scaling x="1" y="1" />
      </ld>
      <sfc>
        <scaling x="1" y="1" />
      </sfc>
    </coordinateInfo>
    <addData>
      <data name="http://www.3s-software.com/plcopenxml/projectinformation" handleUnknown="implementation">
        <ProjectInformation />
      </data>
    </addData>
  </contentHeader>
  <types>
    <dataTypes />
    <pous>
      
    </pous>
  </types>
  <instances><configurations><configuration name="Device"><resource name="Application"><task name="MainTask" interval="t#20ms" priority="1"><pouInstance name="PLC_PRG" typeName="PLC_PRG"/></task><addData><data name="http://www.3s-software.com/plcopenxml/pou" handleUnknown="implementation"><pou name="PLC_PRG" pouType="program">
        <interface>
          <inputVars>
            <variable name="raw">
              <type>
                <INT />
              </type>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="level">
              <type>
                <REAL />
              </type>
            </variable>
            <variable name="delta">
              <type>
                <REAL />
              </type>
            </variable>
            <variable name="root">
              <type>
                <REAL />
              </type>
            </variable>
            <variable name="root_i">
              <type>
                <INT />
              </type>
            </variable>
          </outputVars>
          <localVars>
            <variable name="gain">
              <type>
                <REAL />
              </type>
              <initialValue>
                <simpleValue value="0.5" />
              </initialValue>
            </variable>
            <variable name="prev_level">
              <type>
                <REAL />
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <FBD>
            <vendorElement localId="10000000000">
              <position x="0" y="0" />
              <alternativeText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">FBD Implementation Attributes</xhtml>
              </alternativeText>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbd/implementationattributes" handleUnknown="implementation">
                  <fbdattributes xmlns="">
                    <attribute name="BoxInputFlagsSupported" value="true" />
                  </fbdattributes>
                </data>
              </addData>
            </vendorElement>
            <inVariable localId="10000000001">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>raw</expression>
            </inVariable>
            <block localId="10000000002" typeName="INT_TO_REAL">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="10000000001" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <inVariable localId="10000000003">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>gain</expression>
            </inVariable>
            <block localId="10000000004" typeName="MUL">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="10000000002" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
                <variable formalParameter="In2">
                  <connectionPointIn>
                    <connection refLocalId="10000000003" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <inVariable localId="10000000005">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>4.0</expression>
            </inVariable>
            <block localId="10000000006" typeName="DIV">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="10000000004" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
                <variable formalParameter="In2">
                  <connectionPointIn>
                    <connection refLocalId="10000000005" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <inVariable localId="10000000007">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>0.0</expression>
            </inVariable>
            <block localId="10000000008" typeName="MAX">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="10000000006" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
                <variable formalParameter="In2">
                  <connectionPointIn>
                    <connection refLocalId="10000000007" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <inVariable localId="10000000009">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>100.0</expression>
            </inVariable>
            <block localId="10000000010" typeName="MIN">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="10000000008" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
                <variable formalParameter="In2">
                  <connectionPointIn>
                    <connection refLocalId="10000000009" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <block localId="10000000011" typeName="MOVE">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="10000000010" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <outVariable localId="10000000012">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="10000000011" formalParameter="Out1" />
              </connectionPointIn>
              <expression>level</expression>
            </outVariable>
            <inVariable localId="20000000000">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>level</expression>
            </inVariable>
            <inVariable localId="20000000001">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>prev_level</expression>
            </inVariable>
            <block localId="20000000002" typeName="SUB">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="20000000000" />
                  </connectionPointIn>
                </variable>
                <variable formalParameter="In2">
                  <connectionPointIn>
                    <connection refLocalId="20000000001" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <outVariable localId="20000000003">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20000000002" formalParameter="Out1" />
              </connectionPointIn>
              <expression>delta</expression>
            </outVariable>
            <inVariable localId="30000000000">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>level</expression>
            </inVariable>
            <outVariable localId="30000000001">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="30000000000" />
              </connectionPointIn>
              <expression>prev_level</expression>
            </outVariable>
            <inVariable localId="40000000000">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>raw</expression>
            </inVariable>
            <block localId="40000000001" typeName="INT_TO_REAL">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="40000000000" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <block localId="40000000002" typeName="ABS">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="40000000001" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <block localId="40000000003" typeName="SQRT">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="40000000002" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">REAL</OutputParamTypes>
                </data>
              </addData>
            </block>
            <outVariable localId="40000000004">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="40000000003" formalParameter="Out1" />
              </connectionPointIn>
              <expression>root</expression>
            </outVariable>
            <block localId="40000000005" typeName="REAL_TO_INT">
              <position x="0" y="0" />
              <inputVariables>
                <variable formalParameter="In1">
                  <connectionPointIn>
                    <connection refLocalId="40000000003" formalParameter="Out1" />
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables />
              <outputVariables>
                <variable formalParameter="Out1">
                  <connectionPointOut />
                </variable>
              </outputVariables>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/fbdcalltype" handleUnknown="implementation">
                  <CallType xmlns="">operator</CallType>
                </data>
                <data name="http://www.3s-software.com/plcopenxml/inputparamtypes" handleUnknown="implementation">
                  <InputParamTypes xmlns="" />
                </data>
                <data name="http://www.3s-software.com/plcopenxml/outputparamtypes" handleUnknown="implementation">
                  <OutputParamTypes xmlns="">INT</OutputParamTypes>
                </data>
              </addData>
            </block>
            <outVariable localId="40000000006">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="40000000005" formalParameter="Out1" />
              </connectionPointIn>
              <expression>root_i</expression>
            </outVariable>
          </FBD>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>5f0c2a77-3d9e-4b8a-9c61-2e7a4d0b91f3</ObjectId>
          </data>
        </addData>
      </pou></data></addData></resource></configuration></configurations></instances>
  <addData>
    <data name="http://www.3s-software.com/plcopenxml/projectstructure" handleUnknown="discard">
      <ProjectStructure>
        <Object Name="PLC_PRG" ObjectId="5f0c2a77-3d9e-4b8a-9c61-2e7a4d0b91f3" />
      </ProjectStructure>
    </data>
  </addData>
</project>
