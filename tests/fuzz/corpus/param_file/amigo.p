;SectionFlags for :
ConfigVersion 2.0

;SectionFlags for General settings:
Section General settings
Class Pioneer                ; Class
Subclass amigo             ; Subclass
RobotRadius 180          ; Robot radius in mm
RobotDiagonal 120        ; Half-height to diagonal of octagon
RobotWidth 279           ; Robot width in mm
RobotLength 330          ; Robot length in mm
RobotLengthFront 160      ; Robot distance from center of rotation to front in mm
RobotLengthRear 170       ; Robot distance from center of rotation to rear in mm
Holonomic true           ; Turns in own radius
MaxRVelocity 300         ; Absolute maximum degrees / sec
MaxVelocity 1000         ; Absolute maximum mm / sec
MaxLatVelocity 0         ; Absolute lateral maximum mm / sec
HasMoveCommand true      ; Has built in move command
RequestIOPackets false
RequestEncoderPackets false
SwitchToBaudRate 38400   ; Switch to this baud if non-0 and supported on robot

;SectionFlags for Conversion factors:
Section Conversion factors
AngleConvFactor 0.00153  ; Radians per angular unit (2PI/4096)
DistConvFactor 0.5083     ; Multiplier to mm from robot units
VelConvFactor 0.6154        ; Multiplier to mm/sec from robot units
RangeConvFactor 1      ; Multiplier to mm from sonar units
DiffConvFactor 0.011   ; Ratio of angular velocity to wheel velocity (unused in newer firmware that calculates and returns this)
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
SonarNum 8              ; Number of sonars on the robot.
;SonarUnit <sonarNumber> <x position, mm> <y position, mm> <heading of disc, degrees> <MTX sonarBoard> <MTX sonarBoardUnitPosition> <MTX gain> <MTX detection threshold> <MTX max range> <autonomous driving sensor flag>
SonarUnit 0 76 100 90
SonarUnit 1 125 75 41
SonarUnit 2 150 30 15
SonarUnit 3 150 -30 -15
SonarUnit 4 125 -75 -41
SonarUnit 5 76 -100 -90
SonarUnit 6 -140 -58 -145
SonarUnit 7 -140 58 145

;SectionFlags for Laser parameters:
Section Laser parameters
LaserPX 18
LaserPort COM3
LaserType lms2xx
