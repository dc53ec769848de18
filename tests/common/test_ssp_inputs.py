"""Every component input an .ssp lists is driven by a connection. An input
that nothing drives (a disturbance such as `tau_load`, the robot's
`tau_ext1`) is left out of the component's connectors, so that every master
keeps it at its start value: fmpy's SSP simulation would wire an unconnected
input connector to the source of the connection it looked at before, and
did so to the robot's external torques until this test existed."""
import xml.etree.ElementTree as ET
import zipfile

from fmpy.ssp.simulation import add_path
from fmpy.ssp.ssd import build_path, get_connections, read_ssd

from packages import DIST

NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}


def test_no_ssp_lists_an_input_that_nothing_drives():
    ssps = sorted(DIST.glob("*.ssp"))
    assert len(ssps) >= 6
    for ssp in ssps:
        with zipfile.ZipFile(ssp) as z:
            root = ET.fromstring(z.read("SystemStructure.ssd"))
        ends = {(c.get("endElement"), c.get("endConnector")) for c in root.iter(f"{{{NS['ssd']}}}Connection")}
        for component in root.iter(f"{{{NS['ssd']}}}Component"):
            for connector in component.iter(f"{{{NS['ssd']}}}Connector"):
                if connector.get("kind") == "input":
                    assert (component.get("name"), connector.get("name")) in ends, (ssp.name, component.get("name"), connector.get("name"))
        # And fmpy reads exactly the declared connections, no invented one.
        ssd = read_ssd(str(ssp))
        add_path(ssd.system)
        wired = {build_path(b).split(".", 1)[1] for _, b in get_connections(ssd.system)}
        declared = {f"{e}.{c}" if e else c for e, c in ends}
        assert wired == declared, (ssp.name, wired ^ declared)


def test_the_disturbance_inputs_are_left_at_their_start_in_the_packaged_systems():
    # (MuscleArmClosedLoop drives its tau_load: the disturbance experiment.)
    for ssp, component, name in (("MuscleArmClosedLoop.ssp", "plant", "p_supply"), ("PneumaticMusclePair.ssp", "plant", "tau_load"),
                                 ("PneumaticRobotArm.ssp", "plant", "tau_ext1")):
        with zipfile.ZipFile(DIST / ssp) as z:
            root = ET.fromstring(z.read("SystemStructure.ssd"))
        plant = next(c for c in root.iter(f"{{{NS['ssd']}}}Component") if c.get("name") == component)
        names = [c.get("name") for c in plant.iter(f"{{{NS['ssd']}}}Connector")]
        assert name not in names and any(x in names for x in ("theta", "phi", "q1")), (ssp, names)
