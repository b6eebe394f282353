"""StaticEquilibrium: the force balance of Eq. (2), driven to zero by a Broyden-solved balance."""

from fowt_mdao import om

_DOFS = (("surge", "m", "N"), ("heave", "m", "N"), ("pitch", "rad", "N*m"))


class StaticEquilibrium(om.ExplicitComponent):
    """Residual R = F0 + F_moor(eta) + F_aero - C eta of Eq. (2) (C: hydrostatic + gravitational).

    F0 holds the net buoyancy (heave) and the moment of an RNA weight off the tower axis (pitch).
    Surge has no hydrostatic restoring; the mooring supplies it through F_moor(eta).
    """

    def setup(self):
        for dof, du, fu in _DOFS:
            self.add_input(f"mean_{dof}", 0.0, units=du, desc=f"mean {dof} estimate")
            self.add_output(f"residual_{dof}", 0.0, units=fu, desc=f"{dof} force imbalance of Eq. (2)")
        self.add_input("c33", 0.0, units="N/m", desc="hydrostatic heave stiffness")
        self.add_input("c55_total", 0.0, units="N*m/rad", desc="hydrostatic + gravitational pitch stiffness")
        self.add_input("net_buoyancy", 0.0, units="N", desc="buoyancy minus weight at the undisplaced position")
        self.add_input("weight_moment_pitch", 0.0, units="N*m", desc="pitch moment of an off-axis RNA weight")
        self.add_input("mooring_force_surge", 0.0, units="N", desc="mooring force, surge")
        self.add_input("mooring_force_heave", 0.0, units="N", desc="mooring force, heave")
        self.add_input("mooring_moment_pitch", 0.0, units="N*m", desc="mooring moment, pitch")
        self.add_input("aero_force_surge", 0.0, units="N", desc="mean aerodynamic force, surge (rotor thrust)")
        self.add_input("aero_force_heave", 0.0, units="N", desc="mean aerodynamic force, heave (tilted thrust)")
        self.add_input("aero_moment_pitch", 0.0, units="N*m", desc="mean aerodynamic moment about the origin, pitch")

    def setup_partials(self):
        self.declare_partials("residual_surge", ["mooring_force_surge", "aero_force_surge"], val=1.0)
        self.declare_partials("residual_heave", ["net_buoyancy", "mooring_force_heave", "aero_force_heave"], val=1.0)
        self.declare_partials("residual_heave", ["mean_heave", "c33"])
        self.declare_partials(
            "residual_pitch", ["weight_moment_pitch", "mooring_moment_pitch", "aero_moment_pitch"], val=1.0
        )
        self.declare_partials("residual_pitch", ["mean_pitch", "c55_total"])

    def compute(self, inputs, outputs):
        outputs["residual_surge"] = inputs["mooring_force_surge"] + inputs["aero_force_surge"]
        outputs["residual_heave"] = (
            inputs["net_buoyancy"]
            + inputs["mooring_force_heave"]
            + inputs["aero_force_heave"]
            - inputs["c33"] * inputs["mean_heave"]
        )
        outputs["residual_pitch"] = (
            inputs["weight_moment_pitch"]
            + inputs["mooring_moment_pitch"]
            + inputs["aero_moment_pitch"]
            - inputs["c55_total"] * inputs["mean_pitch"]
        )

    def compute_partials(self, inputs, partials):
        partials["residual_heave", "mean_heave"] = -inputs["c33"]
        partials["residual_heave", "c33"] = -inputs["mean_heave"]
        partials["residual_pitch", "mean_pitch"] = -inputs["c55_total"]
        partials["residual_pitch", "c55_total"] = -inputs["mean_pitch"]
