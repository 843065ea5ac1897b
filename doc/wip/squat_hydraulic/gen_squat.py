import math, sys, json
opts=json.loads(sys.argv[1]) if len(sys.argv)>1 else {}
K=opts.get("k",-0.5); KFF=opts.get("kFF",0.65); CT=opts.get("ct",1); QN=opts.get("QN",5e-4); FV=opts.get("fv",50.0)
AA=math.pi/4*0.025**2; AB=math.pi/4*(0.025**2-0.012**2)
F0={"hip":45.865401,"knee":1272.419996,"ankle":-608.657106}
Lmin={"hip":0.181173,"knee":0.182088,"ankle":0.254390}
Lmax={"hip":0.371103,"knee":0.400000,"ankle":0.305941}
pB=2.0e6
def params(d):
    out=[]
    for k,v in d.items():
        if isinstance(v,bool): t=f'<ssv:Boolean value="{str(v).lower()}"/>'
        elif isinstance(v,int): t=f'<ssv:Integer value="{v}"/>'
        else: t=f'<ssv:Real value="{v!r}"/>'
        out.append(f'                <ssv:Parameter name="{k}">{t}</ssv:Parameter>')
    return "\n".join(out)
def comp(name, model, conns, ps, desc):
    c="\n".join(f'          <ssd:Connector name="{n}" kind="{k}"><ssc:Real/></ssd:Connector>' for n,k in conns)
    return f'''      <!-- {desc} -->
      <ssd:Component name="{name}" source="resources/{model}.fmu">
        <ssd:Connectors>
{c}
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="{name}">
                <ssv:Parameters>
{params(ps)}
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>'''
squat={"ankle":25.0,"knee":100.0,"hip":85.0}; stand={"ankle":0.0,"knee":0.0,"hip":16.0}
common={"bodyMass":80.0,"height":1.75,"segmentTable":3,"legCount":1,"HAT.c_given":0.10158,"HAT.I_given":5.6257,
 "kneeAct.upper_x":-0.06,"kneeAct.upper_y":0.25,"kneeAct.lower_x":-0.06,"kneeAct.lower_y":-0.15}
body=dict(common); ref=dict(common)
for j in ["ankle","knee","hip"]:
    body[f"{j}.mode"]=2; body[f"{j}.q0"]=math.radians(squat[j])
    ref[f"{j}.law"]=3; ref[f"{j}.q0"]=math.radians(squat[j]); ref[f"{j}.amplitude"]=math.radians(stand[j]-squat[j])
    ref[f"{j}.tRise"]=1.0; ref[f"{j}.tHold"]=100.0
acts=[("hip","hipAct",1),("knee","kneeAct",2),("ankle","ankleAct",3)]
bconns=[]
for j,a,n in acts:
    bconns+= [(f"{a}.F","input"),(f"{a}.length","output"),(f"{a}.rate","output"),(f"{a}.arm","output"),(f"{j}.q","output"),(f"{j}.w","output"),(f"{j}.tau_act","output")]
bconns+=[("GRF_x","output"),("GRF_y","output")]
rconns=[(f"{j}.q","output") for j,_,_ in acts]+[(f"{a}.rate","output") for _,a,_ in acts]+[(f"{a}.arm","output") for _,a,_ in acts]+[(f"{j}.tau","output") for j,_,_ in acts]
els=[comp("body","HumanBody",bconns,body,"seed 000 wearer: 80 kg, 1.75 m, slender-rod segments (the seed's inertias), one leg chain carrying the whole HAT; every joint free, moved by the cylinders alone (no muscle torque)"),
     comp("reference","HumanBody",rconns,ref,
          "the motion to follow: the same body driven squat (ankle 25, knee 100, hip 85 deg) -> standing (0, 0, 16 deg) by cycloids in 1 s; its angles are the set points, its actuator rates the feed-forward, its tau/arm the inverse-dynamics actuator forces")]
conn=[]
def c(a,av,b,bv,factor=None,offset=0.0):
    if factor is None and offset==0.0:
        conn.append(f'      <ssd:Connection startElement="{a}" startConnector="{av}" endElement="{b}" endConnector="{bv}"/>'); return
    conn.append(f'''      <ssd:Connection startElement="{a}" startConnector="{av}" endElement="{b}" endConnector="{bv}">
        <ssc:LinearTransformation factor="{1.0 if factor is None else factor}" offset="{offset!r}"/>
      </ssd:Connection>''')
for j,a,n in acts:
    margin=0.015
    L0=Lmin[j]-margin; stroke=round(Lmax[j]-Lmin[j]+2*margin,3)
    pA=(F0[j]+pB*AB)/AA
    cyl={"stroke":stroke,"V_A0":2e-5,"V_B0":2e-5,"Q_N":QN,"f_valve":FV,"C_Li":opts.get("C_Li",5e-13),"p_A_start":pA,"p_B_start":pB}
    els.append(comp(f"cyl{n}","HydraulicCylinder",[("u","input"),("x","input"),("v","input"),("F","output"),("p_A","output"),("p_B","output")],cyl,
        f"actuator {n} ({j}): 25/12 mm bore/rod, stroke {stroke*1e3:.0f} mm (the motion spans {1e3*(Lmax[j]-Lmin[j]):.0f} mm), rod at x = length - {L0*1e3:.1f} mm; valve 30 L/min at 35 bar per land, 50 Hz; internal leakage 5e-13 m3/(s Pa) (0.15 L/min at 50 bar) damps the oil columns; start pressures in static equilibrium with the squat pose (F = {F0[j]:.1f} N at p_B = 20 bar)"))
    pid={"controllerType":CT,"k":K,"yMax":1.0,"withFeedForward":True,"kFF":(opts.get("kFFj",{}).get(j,KFF))}
    if CT!=1: pid["Ti"]=opts.get("Ti",0.5)
    els.append(comp(f"pid{n}","PidController",[("u_s","input"),("u_m","input"),("u_ff","input"),("y","output")],pid,
        f"position loop of the {j}: k = {K} per rad (negative: the moment arm is, extending the cylinder closes the joint), feed-forward of the reference actuator rate (kFF = {KFF} s/m: the valve's rod speed per unit command, about 1.5 m/s)"))
    c("body",f"{a}.length",f"cyl{n}","x",1.0,-L0); c("body",f"{a}.rate",f"cyl{n}","v")
    c(f"cyl{n}","F","body",f"{a}.F")
    c("reference",f"{j}.q",f"pid{n}","u_s"); c("body",f"{j}.q",f"pid{n}","u_m"); c(*(("reference",f"{a}.rate") if opts.get("ff","rate")=="rate" else (f"cyl{n}","F")),f"pid{n}","u_ff")
    c(f"pid{n}","y",f"cyl{n}","u")
ssd=f'''<?xml version="1.0" encoding="UTF-8"?>
<!-- Seed 000: hydraulic lower-limb exoskeleton rising from squat to standing in 1 s. The body's
     joints are free: three HydraulicCylinders (hip, knee, ankle: actuators 1, 2, 3) move it, each
     under a position loop (PidController, P with rate feed-forward) on its joint angle, following a
     reference body driven by the motion law; the run holds the standing posture for 4 s after the
     1 s rise. Geometry, start pressures and strokes from the squat and standing poses: see
     the README (The exoskeleton systems) and doc/wip/squat_hydraulic/. Attachment points: HumanBody's, scaled with height,
     the knee actuator behind the knee (so its moment arm keeps its sign from 100 deg to 0). Pack
     with `exosim pack` (writes dist/squat_hydraulic.ssp). -->
<ssd:SystemStructureDescription version="1.0" name="squat_hydraulic"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="squat_hydraulic">
    <ssd:Elements>
{chr(10).join(els)}
    </ssd:Elements>
    <ssd:Connections>
{chr(10).join(conn)}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="5"/>
  <ssd:Annotations>
    <ssc:Annotation type="org.exosim.master">
      <Master algorithm="iterative" stepSize="1e-3" tolerance="1e-6"/>
    </ssc:Annotation>
  </ssd:Annotations>
</ssd:SystemStructureDescription>
'''
import pathlib
(pathlib.Path(__file__).resolve().parents[3] / "systems" / "squat_hydraulic.ssd").write_text(ssd)
