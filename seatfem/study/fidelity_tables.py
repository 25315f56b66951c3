"""The measured tables behind :func:`seatfem.study.fidelity.choose_fidelity`, one per cushion.

Written by ``python bench/speed_accuracy.py --fidelity-table`` from
``bench/results/speed_accuracy.json`` (what each number is: :mod:`seatfem.study.fidelity`;
``MeshCost(size, stable step, explicit increment, HHT increment, settle)``,
``Setting(integrator, mesh, HHT increments a cycle, error, HHT cycle cost)``,
``Band(measured frequency, settings, reference uncertainty)``; costs in CPU s of one core, NaN
where nothing was measured).
"""

from math import inf, nan

from seatfem.study.cushions import Cushion
from seatfem.study.fidelity_measurements import Band, CushionTable, MeshCost, Setting

#: Measured on code 1e11e8d (6 cycles a point); costs × 0.753131 (explicit) and × 0.992001 (HHT, settle).
TABLES = {
    Cushion.SAF6060: CushionTable(
        meshes=(
            MeshCost(0.03, 6.28e-05, 0.00127, 0.0478, 1.31),
            MeshCost(0.02, 4.6e-05, 0.00143, 0.0672, 1.77),
            MeshCost(0.012, 2.67e-05, 0.00189, 0.132, 4.8),
            MeshCost(0.008, 1.83e-05, 0.00253, nan, 13.6),
        ),
        bands={
            1.0: Band(1.0, (
                Setting('implicit', 0.03, 20, 0.0151, 0.94),
                Setting('implicit', 0.02, 20, 0.0112, 1.47),
                Setting('implicit', 0.03, 40, 0.03, 1.94),
                Setting('implicit', 0.012, 10, 0.0669, 1.55),
                Setting('implicit', 0.02, 40, 0.00409, 2.57),
                Setting('implicit', 0.012, 20, 0.0187, 2.77),
                Setting('implicit', 0.03, 80, 0.0336, 3.64),
                Setting('implicit', 0.012, 40, 0.00334, 4.68),
                Setting('implicit', 0.02, 80, 0.00783, 5.38),
                Setting('implicit', 0.012, 80, 0.000437, 8.41),
            ), 0.00208),
            10.0: Band(10.0, (
                Setting('implicit', 0.03, 20, 0.0606, 1.08),
                Setting('implicit', 0.02, 20, 0.0441, 1.11),
                Setting('explicit', 0.03, None, 0.0546, None, 1.5, 9.05e-05),
                Setting('implicit', 0.02, 40, 0.0395, 1.92),
                Setting('explicit', 0.03, None, 0.0534),
                Setting('explicit', 0.02, None, 0.0407, None, 1.5, 6.6e-05),
                Setting('implicit', 0.012, 20, 0.0236, 2.71),
                Setting('explicit', 0.02, None, 0.0406),
                Setting('implicit', 0.012, 40, 0.0192, 4.8),
                Setting('explicit', 0.012, None, 0.0193, None, 1.5, 3.99e-05),
                Setting('explicit', 0.012, None, 0.0203),
            ), 0.0253),
            20.0: Band(20.0, (
                Setting('explicit', 0.03, None, 0.054, None, 1.5, 9.12e-05),
                Setting('implicit', 0.03, 20, 0.0642, 0.955),
                Setting('explicit', 0.03, None, 0.0539),
                Setting('explicit', 0.02, None, 0.0391, None, 1.5, 6.58e-05),
                Setting('implicit', 0.02, 20, 0.0546, 1.65),
                Setting('explicit', 0.02, None, 0.0424),
                Setting('implicit', 0.02, 40, 0.0437, 2.79),
                Setting('implicit', 0.012, 20, 0.0246, 3.01),
                Setting('explicit', 0.012, None, 0.0154, None, 1.5, 3.97e-05),
                Setting('explicit', 0.012, None, 0.0191),
                Setting('implicit', 0.012, 40, 0.0166, 5.17),
            ), 0.0239),
            inf: Band(50.0, (
                Setting('explicit', 0.03, None, 0.222, None, 1.5, 9.35e-05),
                Setting('explicit', 0.02, None, 0.17, None, 1.5, 6.52e-05),
                Setting('explicit', 0.03, None, 0.218),
                Setting('explicit', 0.02, None, 0.19),
                Setting('explicit', 0.012, None, 0.00919, None, 1.5, 3.95e-05),
                Setting('explicit', 0.012, None, 0.011),
            ), 0.0138),
        }),
    Cushion.ELASTIC15000: CushionTable(
        meshes=(
            MeshCost(0.03, 6.2e-05, 0.00156, 0.0602, 1.44),
            MeshCost(0.02, 4.54e-05, 0.00162, 0.122, 3.37),
            MeshCost(0.012, 2.63e-05, 0.00167, 0.128, 5.01),
            MeshCost(0.008, 1.81e-05, 0.00268, nan, 44.1),
        ),
        bands={
            1.0: Band(1.0, (
                Setting('implicit', 0.03, 20, 0.0412, 1.2),
                Setting('implicit', 0.02, 20, 0.0229, 1.52),
                Setting('implicit', 0.03, 40, 0.058, 2.15),
                Setting('implicit', 0.012, 10, 0.169, 1.48),
                Setting('implicit', 0.012, 20, 0.0231, 2.04),
                Setting('implicit', 0.02, 40, 0.0413, 2.56),
                Setting('implicit', 0.03, 80, 0.0613, 3.38),
                Setting('implicit', 0.012, 40, 0.00444, 4.29),
                Setting('implicit', 0.02, 80, 0.0447, 5.15),
                Setting('implicit', 0.012, 80, 0.000855, 8.41),
            ), 0.0569),
            10.0: Band(10.0, (
                Setting('implicit', 0.03, 20, 0.0403, 1.53),
                Setting('explicit', 0.03, None, 0.012, None, 1.5, 9.28e-05),
                Setting('explicit', 0.02, None, 0.0401, None, 1.5, 6.79e-05),
                Setting('explicit', 0.03, None, 0.00914),
                Setting('implicit', 0.02, 20, 0.0438, 3.21),
                Setting('explicit', 0.02, None, 0.0352),
                Setting('explicit', 0.012, None, 0.0144, None, 1.5, 3.92e-05),
                Setting('implicit', 0.02, 40, 0.0392, 7.41),
                Setting('explicit', 0.012, None, 0.0102),
                Setting('implicit', 0.012, 20, 0.0574, 11.9),
                Setting('explicit', 0.008, None, 0.00385),
            ), 0.00483),
            20.0: Band(20.0, (
                Setting('explicit', 0.03, None, 0.0198, None, 1.5, 9.24e-05),
                Setting('explicit', 0.03, None, 0.0227),
                Setting('explicit', 0.02, None, 0.07, None, 1.5, 6.76e-05),
                Setting('implicit', 0.03, 20, 0.0308, 3.11),
                Setting('explicit', 0.02, None, 0.0747),
                Setting('implicit', 0.02, 20, 0.0532, 3.52),
                Setting('explicit', 0.012, None, 0.0632, None, 1.5, 3.89e-05),
                Setting('explicit', 0.012, None, 0.0638),
                Setting('implicit', 0.02, 40, 0.0643, 6.92),
                Setting('implicit', 0.012, 20, 0.0412, 11.7),
            ), 0.0798),
            inf: Band(50.0, (
                Setting('explicit', 0.03, None, 0.149, None, 1.5, 9.26e-05),
                Setting('explicit', 0.03, None, 0.139),
                Setting('explicit', 0.02, None, 0.127, None, 1.5, 6.8e-05),
                Setting('explicit', 0.02, None, 0.132),
                Setting('explicit', 0.012, None, 0.0731, None, 1.5, 3.93e-05),
                Setting('explicit', 0.012, None, 0.0566),
            ), 0.0707),
        }),
    Cushion.ELASTIC20000: CushionTable(
        meshes=(
            MeshCost(0.03, 6.07e-05, 0.00118, 0.0402, 1.89),
            MeshCost(0.02, 4.4e-05, 0.00127, 0.104, 3.2),
            MeshCost(0.012, 2.57e-05, 0.00159, 0.241, 7.89),
            MeshCost(0.008, 1.78e-05, 0.002, nan, 31),
        ),
        bands={
            1.0: Band(1.0, (
                Setting('implicit', 0.03, 20, 0.0589, 0.748),
                Setting('implicit', 0.02, 20, 0.0511, 1.11),
                Setting('implicit', 0.03, 40, 0.078, 1.58),
                Setting('implicit', 0.02, 40, 0.0661, 1.69),
                Setting('implicit', 0.012, 10, 0.14, 1.45),
                Setting('implicit', 0.03, 80, 0.0813, 3.22),
                Setting('implicit', 0.012, 20, 0.0227, 2.81),
                Setting('implicit', 0.02, 80, 0.0695, 4.45),
                Setting('implicit', 0.012, 40, 0.00446, 4.24),
                Setting('implicit', 0.012, 80, 0.000876, 8.24),
            ), 0.0879),
            10.0: Band(10.0, (
                Setting('implicit', 0.03, 20, 0.0396, 1.67),
                Setting('explicit', 0.03, None, 0.0278, None, 1.5, 9.08e-05),
                Setting('explicit', 0.03, None, 0.0274),
                Setting('explicit', 0.02, None, 0.0393, None, 1.5, 6.58e-05),
                Setting('explicit', 0.02, None, 0.038),
                Setting('implicit', 0.02, 40, 0.035, 4.52),
                Setting('implicit', 0.02, 20, 0.0294, 4.96),
                Setting('explicit', 0.012, None, 0.00274, None, 1.5, 3.81e-05),
                Setting('explicit', 0.012, None, 0.00586),
                Setting('implicit', 0.012, 20, 0.00738, 7.9),
                Setting('explicit', 0.008, None, 0.00133),
                Setting('implicit', 0.012, 40, 0.000848, 27.2),
            ), 0.00166),
            20.0: Band(20.0, (
                Setting('explicit', 0.03, None, 0.0268, None, 1.5, 9.05e-05),
                Setting('explicit', 0.03, None, 0.0311),
                Setting('explicit', 0.02, None, 0.0193, None, 1.5, 6.55e-05),
                Setting('explicit', 0.02, None, 0.0207),
                Setting('implicit', 0.03, 20, 0.0188, 2.3),
                Setting('explicit', 0.012, None, 0.00538, None, 1.5, 3.8e-05),
                Setting('explicit', 0.012, None, 0.00927),
                Setting('implicit', 0.02, 20, 0.0273, 7.03),
                Setting('implicit', 0.02, 40, 0.00789, 10.2),
                Setting('implicit', 0.012, 20, 0.00399, 12.2),
                Setting('implicit', 0.012, 40, 0.00383, 35.6),
            ), 0.0116),
            inf: Band(50.0, (
                Setting('explicit', 0.03, None, 0.0315, None, 1.5, 9.09e-05),
                Setting('explicit', 0.02, None, 0.0918, None, 1.5, 6.58e-05),
                Setting('explicit', 0.03, None, 0.0209),
                Setting('explicit', 0.02, None, 0.0772),
                Setting('explicit', 0.012, None, 0.000914, None, 1.5, 3.83e-05),
                Setting('explicit', 0.012, None, 0.00515),
            ), 0.00644),
        }),
}
