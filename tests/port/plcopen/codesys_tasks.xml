<?xml version='1.0' encoding='utf-8'?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml">
  <fileHeader companyName="" productName="CODESYS" productVersion="CODESYS V3.5 SP19 Patch 2" creationDateTime="2025-03-14T10:12:03.4410000"/>
  <contentHeader name="Unnamed" modificationDateTime="2024-05-21T14:47:53"><coordinateInfo><fbd><scaling x="10" y="10"/></fbd><ld><scaling x="10" y="10"/></ld><sfc><scaling x="10" y="10"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes></dataTypes><pous><pou name="program0" pouType="program"><interface><localVars><variable name="a"><type><BOOL/></type></variable>
<variable name="q"><type><BOOL/></type></variable></localVars></interface>
  <body><FBD>
<inVariable localId="1" height="30" width="50"><position x="10" y="10"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>a</expression></inVariable>
<block localId="2" typeName="NOT" height="60" width="60"><position x="100" y="20"/><inputVariables><variable formalParameter="IN"><connectionPointIn><relPosition x="0" y="30"/><connection refLocalId="1"><position x="100" y="50"/><position x="60" y="50"/></connection></connectionPointIn></variable></inputVariables><inOutVariables/><outputVariables><variable formalParameter="OUT"><connectionPointOut><relPosition x="60" y="30"/></connectionPointOut></variable></outputVariables></block>
<outVariable localId="3" height="30" width="50"><position x="300" y="30"/><connectionPointIn><relPosition x="0" y="15"/><connection refLocalId="2" formalParameter="OUT"><position x="300" y="45"/><position x="200" y="45"/></connection></connectionPointIn><expression>q</expression></outVariable>
  </FBD></body></pou></pous></types>
  <instances><configurations><configuration name="config"><resource name="resource1"><task name="MainTask" interval="PT0.05S" priority="1"><pouInstance name="program0" typeName=""/></task></resource></configuration></configurations></instances>
</project>
