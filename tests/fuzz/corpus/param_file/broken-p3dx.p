;SectionFlags for :
ConfigVersion 2.0

;SectionFlags for General settings:
Section General settings
Class Pioneer                ; Class
Subclass p3dx             ; Subclass
RobotRadius 250          ; Robot radius in mm
RobotDiagonal 120        ; Half-height to diagonal of octagon
RobotWidth 425           ; Robot width in mm
RobotLength 511          ; Robot length in mm
RobotLengthFront 210      ; Robot distance from center of rotation to front in mm
RobotLengthRear 301       ; Robot distance from center of rotation to rear in mm
Holonomic true           ; Turns in own radius
MaxRVelocity 500         ; Absolute maximum degrees / sec
MaxVelocity 2200         ; Absolute maximum mm / sec
MaxLatVelocity 0         ; Absolute lateral maximum mm / sec
HasMoveCommand true      ; Has built in move command
RequestIOPackets false
RequestEncoderPackets false
SwitchToBaudRate 38400   ; Switch to this baud if non-0 and supported on robot

;SectionFlags for Conversion factors:
Section Conversion factors
AngleConvFactor 0.00153  ; Radians per angular unit (2PI/4096)
DistConvFactor 0,485     ; Multiplier to mm from robot units
VelConvFactor 1        ; Multiplier to mm/sec from robot units
RangeConvFactor 1      ; Multiplier to mm from sonar units
DiffConvFactor 0.0056   ; Ratio of angular velocity to wheel velocity (unused in newer firmware that calculates and returns this)
Vel2Divisor 20          ; Divisor for VEL2 commands
GyroScaler 1.626        ; Scaling factor for gyro readings

;SectionFlags for Accessories the robot has:
Section Accessories the robot has
TableSensingIR false
NewTableSensingIR false
FrontBumpers false
NumFrontBumpers 5
RearBumpers false
NumRearBumpers 5

;SectionFlags for IR parameters:
Section IR parameters
IRNum 0

;SectionFlags for Movement control parameters:
Section Movement control parameters
SettableVelMaxes true
TransVelMax 0            ; Maximum desired translational velocity for the robot
RotVelMax 0
SettableAccsDecs true
TransAccel 0
TransDecel 0
RotAccel 0
RotDecel 0

;SectionFlags for Sonar parameters:
Section Sonar parameters
SonarNum 7              ; Number of sonars on the robot.
;SonarUnit <sonarNumber> <x position, mm> <y position, mm> <heading of disc, degrees> <MTX sonarBoard> <MTX sonarBoardUnitPosition> <MTX gain> <MTX detection threshold> <MTX max range> <autonomous driving sensor flag>
SonarUnit 0 69 136 90
SonarUnit 1 114 119 50
SonarUnit 2 148 78 30
SonarUnit 3 166 27
SonarUnit 4 166 -27 -10
SonarUnit 5 148 -78 -30
SonarUnit 6 114 -119 -50
SonarUnit 7 69 -136 -90

;SectionFlags for Laser parameters:
Section Laser parameters
LaserPX 18
LaserPort COM3
LaserType lms2xx
