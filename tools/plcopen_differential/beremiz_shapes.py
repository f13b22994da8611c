# Compact generator of Beremiz-shaped PLCopen FBD projects for experiments.
import sys
def eoa(eo): return ' executionOrderId="%s"' % eo if eo is not None else ""
def project(vars, elems, datatypes="", header='companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-05-21T14:02:11"', task='<task name="task0" priority="0" interval="T#20ms"><pouInstance name="instance0" typeName="program0"/></task>'):
    ELEM = {"BOOL","SINT","INT","DINT","LINT","USINT","UINT","UDINT","ULINT","REAL","LREAL","TIME","BYTE","WORD","DWORD"}
    ty = lambda t: f'<{t}/>' if t in ELEM else f'<derived name="{t}"/>'
    v = "\n".join(f'<variable name="{n}"><type>{ty(t)}</type>' + (f'<initialValue><simpleValue value="{i}"/></initialValue>' if i is not None else '') + '</variable>' for n,t,i in vars)
    return f'''<?xml version='1.0' encoding='utf-8'?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml">
  <fileHeader {header}/>
  <contentHeader name="Unnamed" modificationDateTime="2024-05-21T14:47:53"><coordinateInfo><fbd><scaling x="10" y="10"/></fbd><ld><scaling x="10" y="10"/></ld><sfc><scaling x="10" y="10"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes>{datatypes}</dataTypes><pous><pou name="program0" pouType="program"><interface><localVars>{v}</localVars></interface>
  <body><FBD>
{elems}
  </FBD></body></pou></pous></types>
  <instances><configurations><configuration name="config"><resource name="resource1">{task}</resource></configuration></configurations></instances>
</project>
'''
def invar(id, expr, eo=None): return f'<inVariable localId="{id}"{eoa(eo)} height="30" width="50"><position x="10" y="{id*10}"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>{expr}</expression></inVariable>'
def outvar(id, expr, src, formal=None, eo=None):
    f = f' formalParameter="{formal}"' if formal else ''
    return f'<outVariable localId="{id}"{eoa(eo)} height="30" width="50"><position x="300" y="{id*10}"/><connectionPointIn><relPosition x="0" y="15"/><connection refLocalId="{src}"{f}><position x="300" y="{id*10+15}"/><position x="200" y="{id*10+15}"/></connection></connectionPointIn><expression>{expr}</expression></outVariable>'
def block(id, type, ins, outs, inst=None, eo=None):
    # ins: list of (formal, srcId, srcFormal)
    iv = "".join(f'<variable formalParameter="{f}"><connectionPointIn><relPosition x="0" y="{30+20*k}"/><connection refLocalId="{s}"' + (f' formalParameter="{sf}"' if sf else '') + f'><position x="100" y="{id*10+30+20*k}"/><position x="60" y="{id*10+30+20*k}"/></connection></connectionPointIn></variable>' for k,(f,s,sf) in enumerate(ins))
    ov = "".join(f'<variable formalParameter="{f}"><connectionPointOut><relPosition x="60" y="{30+20*k}"/></connectionPointOut></variable>' for k,f in enumerate(outs))
    n = f' instanceName="{inst}"' if inst else ''
    return f'<block localId="{id}" typeName="{type}"{n}{eoa(eo)} height="60" width="60"><position x="100" y="{id*10}"/><inputVariables>{iv}</inputVariables><inOutVariables/><outputVariables>{ov}</outputVariables></block>'
def inoutvar(id, expr, src, formal=None):
    f = f' formalParameter="{formal}"' if formal else ''
    return f'<inOutVariable localId="{id}" height="30" width="60"><position x="200" y="{id*10}"/><connectionPointIn><relPosition x="0" y="15"/><connection refLocalId="{src}"{f}><position x="200" y="{id*10+15}"/><position x="180" y="{id*10+15}"/></connection></connectionPointIn><connectionPointOut><relPosition x="60" y="15"/></connectionPointOut><expression>{expr}</expression></inOutVariable>'
