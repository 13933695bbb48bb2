"""The Processing algorithms of Slope Change, one module each."""


def algorithm_classes():
    """The algorithm classes the provider offers, in toolbox order."""
    from .change_series import ChangeSeriesAlgorithm
    from .classify_vegetation import ClassifyVegetationAlgorithm
    from .clean_cloud import CleanCloudAlgorithm
    from .cluster_zones import ClusterZonesAlgorithm
    from .ground_filter import GroundFilterAlgorithm
    from .level_of_detection import LevelOfDetectionAlgorithm
    from .morphometry import MorphometryAlgorithm
    from .normal_distance import NormalDistanceAlgorithm
    from .registration import RegistrationAlgorithm

    return [
        CleanCloudAlgorithm,
        GroundFilterAlgorithm,
        ClassifyVegetationAlgorithm,
        RegistrationAlgorithm,
        MorphometryAlgorithm,
        NormalDistanceAlgorithm,
        LevelOfDetectionAlgorithm,
        ClusterZonesAlgorithm,
        ChangeSeriesAlgorithm,
    ]
