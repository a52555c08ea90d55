# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""PNG plots of run logs (matplotlib, Agg backend: no display needed)."""
import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

AXES = ('x (roll)', 'y (pitch)', 'z (yaw)')


def plot_rotation_indices(log, path, title=None):
    """Plot the rotation indices of a run log: excursion phi, omega, H, and CM height.

    Targets present in the log (``phi_target``, ``omega_target``, ``H_target``) are drawn dashed;
    ``contact_active`` (N, K), if present, adds a panel of the contacts offered to the controller.
    """
    t = log['t']
    panels = [('phi', 'excursion phi [rad]'), ('omega', 'angular velocity omega [rad/s]'),
              ('H', 'angular momentum H [kg m²/s]')]
    extra = 2 if 'contact_active' in log else 1
    fig, axes = plt.subplots(len(panels) + extra, 1, figsize=(9, 2.3 * (len(panels) + extra)),
                             sharex=True)
    colors = ('tab:red', 'tab:green', 'tab:blue')
    for ax, (key, label) in zip(axes, panels):
        for i in range(3):
            ax.plot(t, log[key][:, i], color=colors[i], label=AXES[i])
            if f'{key}_target' in log:
                ax.plot(t, log[f'{key}_target'][:, i], color=colors[i], ls='--', lw=1)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(loc='upper left', fontsize=7, ncol=3)
    axes[len(panels)].plot(t, log['com'][:, 2], color='k')
    axes[len(panels)].set_ylabel('CM height [m]', fontsize=8)
    axes[len(panels)].grid(alpha=0.3)
    if 'contact_active' in log:
        ax = axes[-1]
        ax.imshow(np.asarray(log['contact_active']).T, aspect='auto', interpolation='nearest',
                  extent=(t[0], t[-1], len(log['contact_names']) - 0.5, -0.5), cmap='Greys')
        ax.set_yticks(range(len(log['contact_names'])))
        ax.set_yticklabels([str(n) for n in log['contact_names']], fontsize=5)
        ax.set_ylabel('active contacts', fontsize=8)
    axes[-1].set_xlabel('time [s]')
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
